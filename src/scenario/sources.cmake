# SPDX-License-Identifier: MIT
# The scenario layer: TOML scenario files (with includes and --set overrides)
# parsed and validated into a plain ScenarioDef, and written back by
# formatScenario. No physics here; the law headers are used for model names only.
add_library(debond_scenario STATIC
  src/scenario/bonds.cpp
  src/scenario/format.cpp
  src/scenario/loading.cpp
  src/scenario/microbond.cpp
  src/scenario/parse.cpp
  src/scenario/reader.cpp
  src/scenario/regions.cpp
  src/scenario/suggest.cpp
  src/scenario/tree.cpp
  src/scenario/units.cpp
)
target_link_libraries(debond_scenario PUBLIC debond_options PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
