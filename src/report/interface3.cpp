// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The interface of a sphere world's fibre (report/interface3.h): the bond
// list, the debonded fraction, the binned shear stress, the shear-lag curve
// and the unrolled picture, drawn with Cairo onto an image surface (PNG) and
// an SVG surface, each streamed into a string and written so that it appears
// complete and never replaces a file.
#include "report/interface3.h"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/picture.h"
#include "report/picture3.h"

namespace debond {
namespace fs = std::filesystem;

namespace {

constexpr Real kDegPerRad = 180 / kPi;

std::int32_t groupId(const World3& w, const std::string& name) {
  for (std::size_t g = 0; g < w.groupNames.size(); ++g)
    if (w.groupNames[g] == name) return static_cast<std::int32_t>(g);
  throw std::invalid_argument(fmt::format("interface: the world has no group '{}'", name));
}

}  // namespace

std::vector<InterfaceBond> interfaceBonds(const World3& w, std::int32_t fibreGroup,
                                          std::int32_t matrixGroup, FibreAxis axis) {
  std::vector<InterfaceBond> out;
  const ParticleStore3& P = w.particles;
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    for (std::size_t b = 0; b < store.size(); ++b) {
      const std::uint32_t i = store.i[b], j = store.j[b];
      const std::int32_t gi = P.group[i], gj = P.group[j];
      bool fibreIsJ;
      if (gi == fibreGroup && gj == matrixGroup)
        fibreIsJ = false;
      else if (gi == matrixGroup && gj == fibreGroup)
        fibreIsJ = true;
      else
        continue;
      const BondState3& s = store.state[b];
      InterfaceBond ib;
      ib.point = bondContactPoint(P, i, j);
      ib.x = ib.point.x;
      const Real dy = ib.point.y - axis.y0, dz = ib.point.z - axis.z0;
      const Real theta = std::atan2(dz, dy);
      ib.thetaDeg = theta * kDegPerRad;
      if (ib.thetaDeg <= -180) ib.thetaDeg = 180;  // (-180, 180]
      ib.area = bondArea3<M>(store.coeffs[b], P.radius[i], P.radius[j]);
      ib.status = s.status;
      // The force on j is Fn n + Fs, n from i to j: the stored normal of the
      // last step (the plane Fs lies in), else the current line of centres.
      Vec3 n = s.normalDir;
      if (!(lengthSq(n) > 0)) {
        const Vec3 d = P.pos[j] - P.pos[i];
        const Real L = length(d);
        n = L > 0 ? (1 / L) * d : Vec3{};
      }
      const Vec3 onJ = s.normal * n + s.shear;
      ib.forceOnFibre = fibreIsJ ? onJ : -onJ;
      const Real rr = std::sqrt(dy * dy + dz * dz);
      const Vec3 er = rr > 0 ? Vec3{0, dy / rr, dz / rr} : Vec3{0, 1, 0};
      ib.axialForce = ib.forceOnFibre.x;
      ib.shearTraction = ib.area > 0 ? ib.axialForce / ib.area : 0;
      ib.normalTraction = ib.area > 0 ? dot(ib.forceOnFibre, er) / ib.area : 0;
      ib.fibreTag = P.tag[fibreIsJ ? j : i];
      ib.matrixTag = P.tag[fibreIsJ ? i : j];
      out.push_back(ib);
    }
  });
  return out;
}

std::vector<InterfaceBond> interfaceBonds(const World3& w, const std::string& fibreGroup,
                                          const std::string& matrixGroup, FibreAxis axis) {
  return interfaceBonds(w, groupId(w, fibreGroup), groupId(w, matrixGroup), axis);
}

Real debondedFraction(const std::vector<InterfaceBond>& bonds) {
  Real broken = 0, total = 0;
  for (const InterfaceBond& b : bonds) {
    total += b.area;
    if (b.status == BondStatus::Broken) broken += b.area;
  }
  return total > 0 ? broken / total : 0;
}

std::vector<ShearProfileBin> shearProfile(const std::vector<InterfaceBond>& bonds,
                                          const ShearProfileOptions& o) {
  if (!(o.embeddedLength > 0) || !std::isfinite(o.embeddedLength))
    throw std::invalid_argument("shearProfile: the embedded length must be > 0");
  if (o.bins < 1) throw std::invalid_argument("shearProfile: bins must be >= 1");
  if (!(o.fibreRadius > 0) || !std::isfinite(o.fibreRadius))
    throw std::invalid_argument("shearProfile: the fibre radius must be > 0");
  if (!(o.angularCoverage > 0) || !(o.angularCoverage <= 2 * kPi))
    throw std::invalid_argument("shearProfile: the angular coverage must lie in (0, 2 pi]");
  if (!std::isfinite(o.xEntry)) throw std::invalid_argument("shearProfile: xEntry is not finite");
  const Real dx = o.embeddedLength / o.bins;
  std::vector<ShearProfileBin> out(std::size_t(o.bins));
  std::vector<Real> force(out.size(), 0);
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].xFrom = dx * Real(k);
    out[k].xTo = k + 1 == out.size() ? o.embeddedLength : dx * Real(k + 1);
  }
  for (const InterfaceBond& b : bonds) {
    if (b.status == BondStatus::Broken) continue;
    const Real s = b.x - o.xEntry;
    if (!(s >= 0 && s <= o.embeddedLength)) continue;
    const auto k = std::min(std::size_t(s / dx), out.size() - 1);
    force[k] += b.axialForce;
    out[k].bondArea += b.area;
    ++out[k].bonds;
  }
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k].tau = force[k] / (o.fibreRadius * o.angularCoverage * (out[k].xTo - out[k].xFrom));
  return out;
}

void writeShearProfileCsv(const fs::path& path, const std::vector<ShearProfileBin>& profile) {
  CsvWriter csv = CsvWriter::create(path, {"x_um", "tau_MPa", "bonds"});
  for (const ShearProfileBin& b : profile)
    csv.writeRow({0.5e6 * (b.xFrom + b.xTo), 1e-6 * b.tau, double(b.bonds)});
  csv.close();
}

Real shearLagBeta(const ShearLagModel& m) {
  const Real values[] = {m.fibreModulus,       m.fibreRadius,  m.matrixModulus,
                         m.matrixShearModulus, m.matrixRadius, m.matrixArea};
  for (const Real v : values)
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument("shearLagBeta: moduli, radii and area must be > 0");
  if (!(m.matrixRadius > m.fibreRadius))
    throw std::invalid_argument("shearLagBeta: the matrix radius must exceed the fibre radius");
  const Real rf = m.fibreRadius;
  const Real fibreArea = kPi * rf * rf;
  const Real beta2 = 2 * m.matrixShearModulus /
                     (m.fibreModulus * rf * rf * std::log(m.matrixRadius / rf)) *
                     (1 + m.fibreModulus * fibreArea / (m.matrixModulus * m.matrixArea));
  return std::sqrt(beta2);
}

Real shearLagTau(Real force, Real beta, Real fibreRadius, Real embeddedLength, Real x) {
  const Real L = embeddedLength;
  const Real scale = force / (2 * kPi * fibreRadius);
  // beta cosh(beta (L - x)) / sinh(beta L)
  //   = beta e^{-beta x} (1 + e^{-2 beta (L - x)}) / (1 - e^{-2 beta L})
  const Real denominator = -std::expm1(-2 * beta * L);
  if (!(denominator > 0)) return scale / L;  // beta L -> 0: uniform
  return scale * beta * std::exp(-beta * x) * (1 + std::exp(-2 * beta * (L - x))) / denominator;
}

namespace {
// sinh(beta (L - x)) / sinh(beta L) = e^{-beta x} expm1(-2 beta (L - x)) / expm1(-2 beta L):
// the fraction of the load the fibre still carries at x; (L - x) / L as beta L -> 0.
Real carriedFraction(Real beta, Real L, Real x) {
  const Real denominator = std::expm1(-2 * beta * L);
  if (!(denominator < 0)) return (L - x) / L;
  return std::exp(-beta * x) * std::expm1(-2 * beta * (L - x)) / denominator;
}
}  // namespace

Real shearLagMeanTau(Real force, Real beta, Real fibreRadius, Real embeddedLength, Real x0,
                     Real x1) {
  if (!(x1 > x0)) throw std::invalid_argument("shearLagMeanTau: needs x1 > x0");
  const Real L = embeddedLength;
  return force * (carriedFraction(beta, L, x0) - carriedFraction(beta, L, x1)) /
         (2 * kPi * fibreRadius * (x1 - x0));
}

EquivalentCylinder ellipsoidEquivalentCylinder(Real semiAxisB, Real fibreRadius) {
  EquivalentCylinder c;
  c.radius = semiAxisB * std::sqrt(2.0 / 3.0);
  if (!(fibreRadius > 0) || !(c.radius > fibreRadius) || !std::isfinite(c.radius))
    throw std::invalid_argument(
        "ellipsoidEquivalentCylinder: needs b sqrt(2/3) > r_f > 0 (a droplet thicker than the "
        "fibre)");
  c.area = kPi * (c.radius * c.radius - fibreRadius * fibreRadius);
  return c;
}

ShapeComparison compareWithShearLag(const std::vector<ShearProfileBin>& profile, Real beta,
                                    Real embeddedLength) {
  const Real L = embeddedLength;
  if (!(L > 0) || !(beta >= 0))
    throw std::invalid_argument("compareWithShearLag: needs L_e > 0 and beta >= 0");
  std::vector<std::size_t> used;
  Real measuredSum = 0, curveSum = 0;
  std::vector<Real> curve(profile.size(), 0);
  for (std::size_t k = 0; k < profile.size(); ++k) {
    const Real centre = 0.5 * (profile[k].xFrom + profile[k].xTo);
    if (centre < 0.1 * L * (1 - 1e-12) || centre > 0.9 * L * (1 + 1e-12)) continue;
    curve[k] = shearLagMeanTau(1, beta, 1, L, profile[k].xFrom, profile[k].xTo);
    used.push_back(k);
    measuredSum += profile[k].tau;
    curveSum += curve[k];
  }
  if (used.empty())
    throw std::invalid_argument("compareWithShearLag: no bin in the middle 80 % of L_e");
  const Real n = Real(used.size());
  const Real measuredMean = measuredSum / n, curveMean = curveSum / n;
  if (!(measuredMean > 0) || !(curveMean > 0))
    throw std::invalid_argument(
        "compareWithShearLag: the mean shear stress over the middle 80 % is not positive");
  ShapeComparison r;
  r.binsCompared = int(used.size());
  for (const std::size_t k : used) {
    const Real c = curve[k] / curveMean;
    const Real d = std::abs(profile[k].tau / measuredMean - c) / c;
    if (d >= r.maxRelativeDeviation) {
      r.maxRelativeDeviation = d;
      r.atX = 0.5 * (profile[k].xFrom + profile[k].xTo);
    }
  }
  return r;
}

// ---------------------------------------------------------------------------
// The unrolled picture.

namespace {

constexpr Rgb kColorIntact{0.36, 0.56, 0.86};

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void setColor(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

/// The step of at most `maxTicks` + 1 ticks over `range`: 1, 2 or 5 x 10^k.
double niceStep(double range, int maxTicks) {
  const double raw = range / maxTicks;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

/// The angle step: 5, 10, 15, 30, 45, 60 or 90 degrees, the first giving at most `maxTicks`.
double angleStep(double range, int maxTicks) {
  for (const double s : {5.0, 10.0, 15.0, 30.0, 45.0, 60.0, 90.0})
    if (range / s <= maxTicks * (1 + 1e-12)) return s;
  return 90;
}

std::string tickLabel(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0;
  const int decimals = step >= 1 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
  return fmt::format("{:.{}f}", v, decimals);
}

struct Layout {
  double width = 0, height = 0, font = 0;
  double left = 0, right = 0, top = 0, bottom = 0;  // the plot's edges (pixels)
  double xMin = 0, xMax = 0, tMin = 0, tMax = 0;    // um, degrees
  double px(double xUm) const { return left + (xUm - xMin) / (xMax - xMin) * (right - left); }
  double py(double deg) const { return bottom - (deg - tMin) / (tMax - tMin) * (bottom - top); }
};

void text(cairo_t* cr, double x, double y, const std::string& s, double alignX, double alignY) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - alignX * e.width - e.x_bearing, y - alignY * e.height - e.y_bearing);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr);
}

void drawInterface(cairo_t* cr, const std::vector<InterfaceBond>& bonds, const Layout& g,
                   const InterfacePictureOptions& o, const std::string& title) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, g.font);
  setColor(cr, kColorBlack);
  if (!title.empty()) text(cr, 0.5 * (g.left + g.right), 0.5 * g.top, title, 0.5, 0.5);

  // Dots, clipped to the plot: intact first, broken on top.
  cairo_save(cr);
  cairo_rectangle(cr, g.left, g.top, g.right - g.left, g.bottom - g.top);
  cairo_clip(cr);
  const BondStatus order[] = {BondStatus::Intact, BondStatus::Yielded, BondStatus::Broken};
  const Rgb colours[] = {kColorIntact, kColorBlack, kColorRed};
  for (int s = 0; s < 3; ++s) {
    setColor(cr, colours[s]);
    for (const InterfaceBond& b : bonds) {
      if (b.status != order[s]) continue;
      const double x = g.px(1e6 * b.x), y = g.py(b.thetaDeg);
      if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > 1e6 || std::abs(y) > 1e6)
        continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, x, y, o.dotRadiusPx, 0, 2 * kPi);
    }
    cairo_fill(cr);
  }
  cairo_restore(cr);

  // Frame, ticks and labels.
  setColor(cr, kColorBlack);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, g.left, g.top, g.right - g.left, g.bottom - g.top);
  cairo_stroke(cr);
  const double tick = 0.4 * g.font;
  const double xs = niceStep(g.xMax - g.xMin, 8);
  for (double v = std::ceil(g.xMin / xs - 1e-9) * xs; v <= g.xMax + 1e-9 * xs; v += xs) {
    const double x = g.px(v);
    cairo_move_to(cr, x, g.bottom);
    cairo_line_to(cr, x, g.bottom + tick);
    cairo_stroke(cr);
    text(cr, x, g.bottom + tick + 0.2 * g.font, tickLabel(v, xs), 0.5, 0);
  }
  const double ts = angleStep(g.tMax - g.tMin, 8);
  for (double v = std::ceil(g.tMin / ts - 1e-9) * ts; v <= g.tMax + 1e-9 * ts; v += ts) {
    const double y = g.py(v);
    cairo_move_to(cr, g.left - tick, y);
    cairo_line_to(cr, g.left, y);
    cairo_stroke(cr);
    text(cr, g.left - tick - 0.3 * g.font, y, tickLabel(v, ts), 1, 0.5);
  }
  text(cr, 0.5 * (g.left + g.right), g.height - 0.4 * g.font, "x along the fibre (um)", 0.5, 1);
  cairo_save(cr);
  cairo_translate(cr, 0.5 * g.font, 0.5 * (g.top + g.bottom));
  cairo_rotate(cr, -0.5 * kPi);
  text(cr, 0, 0, "angle around the fibre, atan2(z, y) (degree)", 0.5, 0);
  cairo_restore(cr);

  // Legend, right of the plot, with the count of each state.
  std::size_t counts[3] = {0, 0, 0};
  for (const InterfaceBond& b : bonds) ++counts[static_cast<int>(b.status)];
  const char* names[] = {"intact", "yielding", "broken"};
  const double lx = g.right + 1.2 * g.font;
  for (int s = 0; s < 3; ++s) {
    const double y = g.top + (1 + 1.6 * s) * g.font;
    setColor(cr, colours[s]);
    cairo_arc(cr, lx, y, std::max(o.dotRadiusPx, 0.35 * g.font), 0, 2 * kPi);
    cairo_fill(cr);
    setColor(cr, kColorBlack);
    text(cr, lx + 0.8 * g.font, y, fmt::format("{} ({})", names[s], counts[s]), 0, 0.5);
  }
}

std::string render(const std::vector<InterfaceBond>& bonds, const Layout& g,
                   const InterfacePictureOptions& o, const std::string& title, bool svg,
                   const fs::path& path) {
  std::string out;
  cairo_surface_t* surface =
      svg ? cairo_svg_surface_create_for_stream(appendToString, &out, g.width, g.height)
          : cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(g.width), int(g.height));
  if (svg) cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PX);
  cairo_t* cr = cairo_create(surface);
  drawInterface(cr, bonds, g, o, title);
  cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  if (svg) {
    cairo_surface_finish(surface);  // the SVG is streamed out here
    if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  } else if (status == CAIRO_STATUS_SUCCESS) {
    status = cairo_surface_write_to_png_stream(surface, appendToString, &out);
  }
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(
        fmt::format("cairo: {}: {}", path.string(), cairo_status_to_string(status)));
  return out;
}

/// Write `content` to `path` so that the file appears complete and never
/// replaces one: written atomically beside it (`path.part`), then hard-linked
/// to `path`, which fails when `path` exists.
void writeNewFile(const fs::path& path, const std::string& content) {
  const fs::path part = path.string() + ".part";
  writeFileAtomic(part, content);
  std::error_code ec;
  fs::create_hard_link(part, path, ec);
  std::error_code ignored;
  fs::remove(part, ignored);
  if (ec)
    throw std::runtime_error(
        fmt::format("cannot write '{}': {}", path.string(),
                    ec == std::errc::file_exists ? "it already exists" : ec.message()));
}

}  // namespace

void writeInterfacePicture(const std::vector<InterfaceBond>& bonds, const fs::path& pngPath,
                           const fs::path& svgPath, const std::string& title,
                           const InterfacePictureOptions& o) {
  if (o.widthPx < 200 || o.widthPx > 16384 || o.heightPx < 150 || o.heightPx > 16384)
    throw std::invalid_argument("interface picture: width 200..16384, height 150..16384 px");
  if (!(o.dotRadiusPx > 0) || !(o.thetaMaxDeg > o.thetaMinDeg) || !(o.xMax >= o.xMin) ||
      !std::isfinite(o.thetaMinDeg) || !std::isfinite(o.thetaMaxDeg) || !std::isfinite(o.xMin) ||
      !std::isfinite(o.xMax))
    throw std::invalid_argument(
        "interface picture: needs a dot radius > 0, thetaMax > thetaMin and xMax >= xMin");
  for (const fs::path& p : {pngPath, svgPath}) {
    std::error_code ec;
    if (!p.empty() && fs::exists(fs::symlink_status(p, ec)))
      throw std::runtime_error(fmt::format(
          "cannot write '{}': it already exists (pictures are never overwritten)", p.string()));
  }
  Layout g;
  g.width = o.widthPx;
  g.height = o.heightPx;
  g.font = std::max(11.0, std::round(o.widthPx / 80.0));
  g.left = 5.0 * g.font;
  g.right = g.width - 10.0 * g.font;
  g.top = 2.4 * g.font;
  g.bottom = g.height - 3.4 * g.font;
  if (!(g.right - g.left > 50) || !(g.bottom - g.top > 50))
    throw std::invalid_argument("interface picture: too small for its labels");
  g.tMin = o.thetaMinDeg;
  g.tMax = o.thetaMaxDeg;
  if (o.xMax > o.xMin) {
    g.xMin = 1e6 * o.xMin;
    g.xMax = 1e6 * o.xMax;
  } else {
    double lo = 0, hi = 0;
    bool any = false;
    for (const InterfaceBond& b : bonds) {
      if (!std::isfinite(b.x) || std::abs(b.x) > 1) continue;  // a blow-up, not a specimen
      lo = any ? std::min(lo, 1e6 * b.x) : 1e6 * b.x;
      hi = any ? std::max(hi, 1e6 * b.x) : 1e6 * b.x;
      any = true;
    }
    const double margin = any && hi > lo ? 0.03 * (hi - lo) : 1;
    g.xMin = lo - margin;
    g.xMax = hi + margin;
  }
  const std::string png = render(bonds, g, o, title, false, pngPath);
  const std::string svg =
      svgPath.empty() ? std::string() : render(bonds, g, o, title, true, svgPath);
  writeNewFile(pngPath, png);
  if (!svgPath.empty()) writeNewFile(svgPath, svg);
}

}  // namespace debond
