// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Sections and projections of the sphere world (picture3.h): the geometry in
// the plane's coordinates, then one PictureScene for io/picture.h.
#include "report/picture3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "laws/contact_frame3.h"

namespace debond {
namespace {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every yielded or broken bond, with the depth test `keep` on its contact point.
template <class Keep>
void addDots(const World3& w, const PlaneFrame3& f, Keep keep, std::vector<ViewDot3>& dots) {
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      const BondStatus s = store.state[b].status;
      if (s == BondStatus::Intact) continue;
      const Vec3 xc = bondContactPoint(w.particles, store.i[b], store.j[b]);
      const Real d = f.depth(xc);
      if (!keep(d)) continue;
      dots.push_back({f.project(xc), d, s, store.i[b], store.j[b]});
    }
  });
}

}  // namespace

PlaneFrame3 planeFrame(const SectionView3& view) {
  const Real nl = length(view.normal);
  if (!finite(view.normal) || !(nl > 0) || !std::isfinite(nl)) {
    throw std::invalid_argument("picture3: the plane's normal must be a non-zero finite vector");
  }
  if (!finite(view.origin) || !finite(view.up)) {
    throw std::invalid_argument("picture3: the plane's origin and up must be finite");
  }
  PlaneFrame3 f;
  f.origin = view.origin;
  f.n = (1 / nl) * view.normal;
  const Vec3 upInPlane = view.up - dot(view.up, f.n) * f.n;
  const Real ul = length(upInPlane);
  if (!(ul > 1e-9 * length(view.up))) {
    throw std::invalid_argument("picture3: the picture's up direction is parallel to the normal");
  }
  f.ey = (1 / ul) * upInPlane;
  f.ex = cross(f.ey, f.n);
  return f;
}

Real meanSphereDiameter(const World3& w) {
  const auto& r = w.particles.radius;
  if (r.empty()) return 0;
  return 2 * std::accumulate(r.begin(), r.end(), Real{0}) / Real(r.size());
}

Vec3 bondContactPoint(const ParticleStore3& P, std::uint32_t i, std::uint32_t j) {
  return sphereFrame(P.pos[i], P.pos[j], P.radius[i], P.radius[j], {}, {}, {}, {}, 0, {}).xc;
}

ViewGeometry3 sectionGeometry(const World3& w, const SectionView3& view) {
  const PlaneFrame3 f = planeFrame(view);
  const ParticleStore3& P = w.particles;
  ViewGeometry3 g;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Real d = f.depth(P.pos[p]);
    const Real r = P.radius[p];
    if (!(std::abs(d) < r)) continue;  // NaN fails too
    g.discs.push_back(
        {std::uint32_t(p), f.project(P.pos[p]), std::sqrt(r * r - d * d), d, P.group[p]});
  }
  if (view.damageDots) {
    const Real halfWidth = 0.5 * meanSphereDiameter(w);
    addDots(
        w, f, [halfWidth](Real d) { return std::abs(d) <= halfWidth; }, g.dots);
  }
  return g;
}

ViewGeometry3 projectionGeometry(const World3& w, const SectionView3& view) {
  const PlaneFrame3 f = planeFrame(view);
  const ParticleStore3& P = w.particles;
  ViewGeometry3 g;
  g.discs.reserve(P.size());
  for (std::size_t p = 0; p < P.size(); ++p) {
    g.discs.push_back(
        {std::uint32_t(p), f.project(P.pos[p]), P.radius[p], f.depth(P.pos[p]), P.group[p]});
  }
  // A strict weak order even with NaN depths (a blown-up world): NaN first.
  constexpr Real kLowest = -std::numeric_limits<Real>::infinity();
  auto key = [](Real d) { return std::isnan(d) ? kLowest : d; };
  std::stable_sort(g.discs.begin(), g.discs.end(), [&](const ViewDisc3& a, const ViewDisc3& b) {
    return key(a.depth) < key(b.depth);
  });
  if (view.damageDots)
    addDots(
        w, f, [](Real) { return true; }, g.dots);
  return g;
}

void writeWorldPicture3(const World3& w, const std::filesystem::path& pngPath,
                        const std::filesystem::path& svgPath, const std::string& title,
                        const SectionView3& view, Picture3Mode mode,
                        std::optional<PictureBox> box) {
  const ViewGeometry3 g =
      mode == Picture3Mode::Section ? sectionGeometry(w, view) : projectionGeometry(w, view);
  std::vector<Vec2> pos;
  std::vector<Real> radius;
  std::vector<std::int32_t> group;
  pos.reserve(g.discs.size());
  radius.reserve(g.discs.size());
  group.reserve(g.discs.size());
  for (const ViewDisc3& d : g.discs) {
    pos.push_back(d.centre);
    radius.push_back(d.radius);
    group.push_back(d.group);
  }
  PictureScene scene;
  scene.pos = pos;
  scene.radius = radius;
  scene.group = group;
  scene.title = title;
  scene.view = box;
  // Colours by group name, as the disc pictures.
  for (std::int32_t k = 0; k < w.groupCount(); ++k) {
    const std::string& name = w.groupNames[std::size_t(k)];
    scene.groupColors.push_back(name == "fibre"    ? kColorFibre
                                : name == "matrix" ? kColorMatrix
                                                   : defaultGroupColor(k));
  }
  for (const ViewDot3& d : g.dots) {
    scene.markers.push_back({d.at, d.status == BondStatus::Broken ? kColorRed : kColorBlack});
  }
  PictureOptions opt;
  if (mode == Picture3Mode::Projection) {
    opt.keepDiscOrder = true;
    opt.outlines = true;
  }
  writePicture(scene, opt, pngPath.string(), svgPath.string());
}

}  // namespace debond
