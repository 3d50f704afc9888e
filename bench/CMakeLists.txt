# SPDX-License-Identifier: MIT
include(engine.cmake OPTIONAL)
include(specimen.cmake OPTIONAL)
