// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// What the exchange tests share: the materials and bond rules of a fibre and
// a matrix group, a packed specimen under them, and a fixture that writes
// files into a fresh folder and builds scenarios from them.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/parse.h"
#include "setup/build_world.h"
#include "setup/specimen_export.h"

namespace debond::exchange_test {

namespace fs = std::filesystem;

inline const char* const kMaterials = R"(
[world]
thickness = "1 um"

[[material]]
name = "glass"
density = "2540 kg/m^3"
contact_modulus = "75 GPa"
stiffness_ratio = 2.5
friction = 0.5

[[material]]
name = "epoxy"
density = "1200 kg/m^3"
contact_modulus = "4.4 GPa"
stiffness_ratio = 6
friction = 0.4

[[bonds.rule]]
groups = ["fibre", "fibre"]
kind = "fibre"
model = "parallel_bond"
modulus = "75 GPa"
stiffness_ratio = 2.5
tensile_strength = "2 GPa"
shear_strength = "2 GPa"

[[bonds.rule]]
groups = ["matrix", "matrix"]
kind = "matrix"
model = "softening_bond"
modulus = "4.4 GPa"
stiffness_ratio = 6
tensile_stress = "85 MPa"
shear_stress = "85 MPa"
max_plastic_disp = "2 um"

[[bonds.rule]]
groups = ["fibre", "matrix"]
kind = "interface"
model = "contact_bond"
modulus = "3.3 GPa"
tensile_strength = 0.05
shear_strength = 0.05

[stop]
steps = 10
)";

inline const char* const kPacked = R"(
name = "packed"
[[group]]
name = "fibre"
material = "glass"
region = { shape = "rectangle", min = [0, 0], max = ["14 um", "30 um"] }

[[group]]
name = "matrix"
material = "epoxy"

[specimen]
kind = "random"
region = { shape = "rectangle", min = [0, 0], max = ["30 um", "30 um"] }
radius_min = "1 um"
radius_max = "1.5 um"
porosity = 0.16
seed = 3
)";

inline const char* const kGroups = R"(
[[group]]
name = "fibre"
material = "glass"

[[group]]
name = "matrix"
material = "epoxy"
)";

class Exchange : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir =
        fs::temp_directory_path() / ("debond-exchange-" + std::to_string(::getpid()) + "-" + test);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
  }

  /// Parse and build a scenario; empty errors expected unless `mayFail`.
  BuildResult build(const std::string& name, const std::string& text, bool mayFail = false) {
    write(name, text);
    const ParseResult parsed = parseScenario((dir / name).string(), {});
    if (!parsed.scenario) {
      BuildResult failed;
      for (const auto& d : parsed.errors) failed.errors.push_back(formatDiagnostic(d));
      EXPECT_TRUE(mayFail) << failed.errors.front();
      return failed;
    }
    BuildResult b = buildWorld(*parsed.scenario);
    if (!mayFail) {
      EXPECT_TRUE(b.errors.empty()) << b.errors.front();
    }
    return b;
  }

  static std::string csvScenario(const std::string& specimen) {
    return "name = \"imported\"\n" + std::string(kGroups) + "\n[specimen]\nkind = \"csv\"\n" +
           specimen + kMaterials;
  }

  fs::path dir;
};

// Velocities and spins that differ from particle to particle, so that the
// first steps move every contact and bond.
inline void stir(World& w) {
  ParticleStore& P = w.particles;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Real k = Real(P.tag[p]);
    P.vel[p] = {0.3 * std::sin(1.7 * k), 0.2 * std::cos(2.3 * k)};
    P.spin[p] = 1e4 * std::sin(0.9 * k);
  }
}

inline bool anyHas(const BuildResult& b, const std::string& part) {
  for (const auto& e : b.errors)
    if (e.find(part) != std::string::npos) return true;
  return false;
}

inline std::string all(const BuildResult& b) {
  std::string s;
  for (const auto& e : b.errors) s += e + "\n";
  return s;
}

inline const char* const kFew =
    "x,y,radius,group,tag\n"
    "0,0,1e-6,fibre,0\n"
    "2e-6,0,1e-6,matrix,1\n"
    "4e-6,0,1e-6,matrix,2\n";

}  // namespace debond::exchange_test
