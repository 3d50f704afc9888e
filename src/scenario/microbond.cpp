// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// [microbond]: the 3D microbond specimen's parameters (docs/scenarios.md,
// "[microbond]"). The set-up (setup/microbond3.h) turns them into the
// specimen region, the groups, the held end, the symmetry walls and the blades.
#include <fmt/format.h>

#include <algorithm>

#include "scenario/sections.h"
#include "scenario/units.h"

namespace debond {

void readMicrobond3(TableReader& top, const std::vector<std::string>& materials, MicrobondDef& m) {
  m.enabled = true;
  m.at = top.position("microbond");
  const toml::table* t = top.subtable("microbond");
  if (!t) {
    // Every key at its default; the materials must still exist.
    for (const std::string* name : {&m.fibreMaterial, &m.matrixMaterial})
      if (std::find(materials.begin(), materials.end(), *name) == materials.end())
        top.error(
            "type",
            fmt::format("a 3D microbond takes material '{}' by default, but no "
                        "[[material]] has that name; give [microbond] {}",
                        *name, name == &m.fibreMaterial ? "fibre_material" : "matrix_material"));
    return;
  }
  TableReader q(top.sink(), *t, top.keyPath("microbond"));
  m.at = q.position();
  const Bounds positive = Bounds::positive();
  q.real("fibre_radius", m.fibreRadius, quantity::kLength, positive);
  const bool length = q.real("embedded_length", m.embeddedLength, quantity::kLength, positive);
  // The paper's aspect b / (L_e / 2) unless the height is given.
  if (!q.has("droplet_height") && length) m.dropletHeight = m.embeddedLength * (143.3 / 366.7);
  q.real("droplet_height", m.dropletHeight, quantity::kLength, positive);
  q.real("overhang_loaded", m.overhangLoaded, quantity::kLength, positive);
  q.real("overhang_free", m.overhangFree, quantity::kLength, Bounds::nonNegative());
  q.real("held_length", m.heldLength, quantity::kLength, positive);
  for (const char* key : {"fibre_material", "matrix_material"}) {
    std::string& name =
        std::string_view(key) == "fibre_material" ? m.fibreMaterial : m.matrixMaterial;
    q.text(key, name);
    checkNames(q, key, {name}, materials, "material", false);
  }
  const bool fibreMin =
      q.real("fibre_sphere_radius_min", m.fibreSphereRadiusMin, quantity::kLength, positive);
  const bool fibreMax =
      q.real("fibre_sphere_radius_max", m.fibreSphereRadiusMax, quantity::kLength, positive);
  if (fibreMin != fibreMax)
    q.error(fibreMin ? "fibre_sphere_radius_min" : "fibre_sphere_radius_max",
            "fibre_sphere_radius_min and fibre_sphere_radius_max go together: give both or "
            "neither");
  else if (fibreMin && m.fibreSphereRadiusMax < m.fibreSphereRadiusMin)
    q.error("fibre_sphere_radius_max",
            fmt::format("fibre_sphere_radius_max ({} m) must be >= fibre_sphere_radius_min ({} m)",
                        m.fibreSphereRadiusMax, m.fibreSphereRadiusMin));
  else if (fibreMin && 2 * m.fibreSphereRadiusMax > m.fibreRadius)
    q.error("fibre_sphere_radius_max",
            fmt::format("fibre_sphere_radius_max ({} m) must be at most half fibre_radius ({} m): "
                        "the fibre is at least one sphere across its radius",
                        m.fibreSphereRadiusMax, m.fibreRadius));
  q.real("interface_gap_tolerance", m.interfaceGapTolerance, quantity::kLength,
         Bounds::nonNegative());
  q.real("pressure_sample_fraction", m.pressureSampleFraction, quantity::kNumber,
         Bounds::range(0, 1, true, false));
  q.real("fibre_modulus", m.fibreModulus, quantity::kPressure, positive);
  q.real("matrix_modulus", m.matrixModulus, quantity::kPressure, positive);
  q.real("matrix_poisson", m.matrixPoisson, quantity::kNumber, Bounds::range(-1, 0.5, true, true));
  q.boolean("fibre_breaks", m.fibreBreaks);
  q.choice("symmetry", m.symmetry, {{"quarter", "quarter"}, {"full", "full"}});
  q.choice("symmetry_plane", m.symmetryPlane, {{"roller", "roller"}, {"contact", "contact"}});
  q.choice("interface_area", m.interfaceArea, {{"bonds", "bonds"}, {"matched", "matched"}});
  if (m.dropletHeight <= m.fibreRadius)
    q.error(q.has("droplet_height") ? "droplet_height" : "fibre_radius",
            fmt::format("droplet_height ({} m) must exceed fibre_radius ({} m): the droplet "
                        "surrounds the fibre",
                        m.dropletHeight, m.fibreRadius));
  if (m.heldLength >= m.overhangLoaded)
    q.error("held_length", fmt::format("held_length ({} m) must be shorter than overhang_loaded "
                                       "({} m): the held spheres stay clear of the droplet",
                                       m.heldLength, m.overhangLoaded));
  q.finish();
}

}  // namespace debond
