# SPDX-License-Identifier: Apache-2.0
# cmake/LanecastDependencyFixes.cmake — repairs of Debian 12's CMake packages of lanecast's
# dependencies, applied after their find_package (by CMakeLists.txt and by the installed
# lanecastConfig.cmake, so a consumer's build sees the same targets as lanecast's own).
# Each fix only removes an entry that cannot work; a package without the defect is unchanged.

# Debian 12's libxsimd-dev exports INTERFACE_LINK_LIBRARIES "xtl" but does not depend on xtl-dev,
# so linking `xsimd` fails with "cannot find -lxtl". xsimd is header-only and lanecast does not
# enable XSIMD_ENABLE_XTL_COMPLEX: drop the bogus link item.
macro(lanecast_fix_xsimd)
  if(TARGET xsimd AND NOT TARGET xtl)
    set_property(TARGET xsimd PROPERTY INTERFACE_LINK_LIBRARIES "")
  endif()
endmacro()

# Debian 12's OpenImageIO config lists /usr/include/opencv4 among its include directories
# without depending on libopencv-dev; CMake refuses non-existent include paths, so keep only
# the real ones.
macro(lanecast_fix_openimageio)
  if(TARGET OpenImageIO::OpenImageIO)
    get_target_property(_lanecast_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
    set(_lanecast_oiio_existing "")
    foreach(_lanecast_dir IN LISTS _lanecast_oiio_includes)
      if(EXISTS "${_lanecast_dir}")
        list(APPEND _lanecast_oiio_existing "${_lanecast_dir}")
      endif()
    endforeach()
    set_property(TARGET OpenImageIO::OpenImageIO PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_lanecast_oiio_existing}")
  endif()
endmacro()
