// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The yardstick case B1 is measured against: the least work a 2D
// bonded-disc step can do. A hexagonal lattice of discs, every neighbour
// pair joined by a parallel bond (normal, shear and moment springs,
// incremental), leapfrog integration with local damping, the end strips
// pulled apart; no contact detection and no breakage beyond a strength test.
// Built as target debond_naive_bond_kernel (-O3 -march=native -ffast-math);
// bench/run_all.sh runs it beside B1 and prints the ratio B1 / naive.
// Run: debond_naive_bond_kernel 140 72 10000   (nx ny steps; 10 080 discs),
// prints ns per particle-step.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
int main(int argc, char** argv) {
  const int nx = argc > 1 ? atoi(argv[1]) : 140, ny = argc > 2 ? atoi(argv[2]) : 72;
  const int steps = argc > 3 ? atoi(argv[3]) : 20000;
  const double R = 1e-6, rho = 2500, t = 1, E = 6e10;
  const int n = nx * ny;
  std::vector<double> x(n), y(n), vx(n, 0), vy(n, 0), w(n, 0), fx(n), fy(n), m(n), mi(n), im(n),
      ii(n);
  std::vector<char> fixed(n, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      int k = j * nx + i;
      x[k] = 2 * R * i + (j % 2) * R;
      y[k] = j * R * std::sqrt(3.0);
      m[k] = rho * M_PI * R * R * t;
      mi[k] = 0.5 * m[k] * R * R;
      im[k] = 1 / m[k];
      ii[k] = 1 / mi[k];
      if (i < 2) fixed[k] = 1;
      if (i >= nx - 2) fixed[k] = 2;
    }
  std::vector<int> bi, bj;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      int k = j * nx + i;
      if (i + 1 < nx) {
        bi.push_back(k);
        bj.push_back(k + 1);
      }
      if (j + 1 < ny) {
        int off = (j % 2) ? 0 : -1;
        if (i + off >= 0) {
          bi.push_back(k);
          bj.push_back((j + 1) * nx + i + off);
        }
        if (i + off + 1 < nx) {
          bi.push_back(k);
          bj.push_back((j + 1) * nx + i + off + 1);
        }
      }
    }
  const int nb = bi.size();
  std::vector<double> Fn(nb, 0), Fs(nb, 0), Mb(nb, 0);
  std::vector<float> mom(n);
  const double A = 2 * R * t, J = 2.0 / 3.0 * R * R * R * t, kn = E / (2 * R), ks = kn / 2.5;
  const double dt = 0.2 * std::sqrt(m[0] / (kn * A * 6));
  const double vpull = 0.1, sc = 1e9;
  int broken = 0;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<double> tq(n);
  for (int s = 0; s < steps; ++s) {
    for (int k = 0; k < n; ++k) {
      fx[k] = 0;
      fy[k] = 0;
      tq[k] = 0;
    }
    for (int b = 0; b < nb; ++b) {
      const int i = bi[b], j = bj[b];
      double dx = x[j] - x[i], dy = y[j] - y[i];
      double L = std::sqrt(dx * dx + dy * dy), nxv = dx / L, nyv = dy / L;
      double rvx = vx[j] - vx[i] - R * (w[i] + w[j]) * (-nyv) * 0, rvy = vy[j] - vy[i];
      // contact-point velocity with rotation
      rvx = vx[j] - vx[i] + (w[j] + w[i]) * R * nyv;
      rvy = vy[j] - vy[i] - (w[j] + w[i]) * R * nxv;
      double dun = -(rvx * nxv + rvy * nyv) * dt, dus = (rvx * -nyv + rvy * nxv) * dt;
      double fn = Fn[b] + kn * A * dun, fs = Fs[b] - ks * A * dus,
             mb = Mb[b] - kn * J * (w[j] - w[i]) * dt;
      double sig = -fn / A + std::fabs(mb) * R / J, tau = std::fabs(fs) / A;
      if (sig >= sc || tau >= sc) {
        fn = fs = mb = 0;
        ++broken;
      }
      Fn[b] = fn;
      Fs[b] = fs;
      Mb[b] = mb;
      double Fx = fn * nxv - fs * nyv, Fy = fn * nyv + fs * nxv;
      fx[j] += Fx;
      fy[j] += Fy;
      fx[i] -= Fx;
      fy[i] -= Fy;
      double tqb = -R * fs;  // (x_c-x_j) x F_j with x_c-x_j = -R n
      tq[j] += tqb + mb;
      tq[i] += tqb - mb;
    }
    for (int k = 0; k < n; ++k) {
      if (fixed[k]) {
        vx[k] = fixed[k] == 1 ? -vpull : vpull;
        vy[k] = 0;
        w[k] = 0;
      } else {
        // PFC local damping 0.7
        double ax = fx[k] - 0.7 * std::fabs(fx[k]) * (vx[k] > 0 ? 1 : -1);
        double ay = fy[k] - 0.7 * std::fabs(fy[k]) * (vy[k] > 0 ? 1 : -1);
        double aw = tq[k] - 0.7 * std::fabs(tq[k]) * (w[k] > 0 ? 1 : -1);
        vx[k] += dt * ax * im[k];
        vy[k] += dt * ay * im[k];
        w[k] += dt * aw * ii[k];
      }
      x[k] += dt * vx[k];
      y[k] += dt * vy[k];
    }
  }
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double sumf = 0;
  for (int b = 0; b < nb; ++b) sumf += Fn[b];
  printf(
      "particles %d bonds %d steps %d seconds %.3f ns/particle-step %.2f bonds/particle %.2f check "
      "%.3e broken %d\n",
      n, nb, steps, sec, sec * 1e9 / (double(n) * steps), double(nb) / n, sumf, broken);
}
