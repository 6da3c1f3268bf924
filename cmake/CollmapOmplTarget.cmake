# SPDX-License-Identifier: MIT
# OMPL 1.5.2's config defines only OMPL_INCLUDE_DIR(S) / OMPL_LIBRARIES, no target, and its
# OMPL_LIBRARIES names Boost libraries that may be absent: wrap libompl itself (the first entry)
# in the namespaced imported target collmap_dep::ompl. Used by the build
# (CollmapDependencies.cmake, which adds the compile interface) and by the installed package
# config (collmap_planning calls OMPL, so consumers of it link libompl).
if(NOT TARGET collmap_dep::ompl)
  list(GET OMPL_LIBRARIES 0 _collmap_ompl_lib)
  add_library(collmap_dep::ompl SHARED IMPORTED)
  set_target_properties(collmap_dep::ompl PROPERTIES
    IMPORTED_LOCATION "${_collmap_ompl_lib}"
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}")
  unset(_collmap_ompl_lib)
endif()
