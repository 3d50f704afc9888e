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
  q.choice("symmetry", m.symmetry, {{"quarter", "quarter"}, {"full", "full"}});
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
