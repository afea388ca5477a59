# Third-party packages, each wrapped so that the module using it links it PRIVATE.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

# Bullet: Debian ships a float and a float64 build side by side. We use the
# float64 one; its config file is BulletConfig-float64.cmake and carries the
# precision define, which every translation unit that includes a Bullet header
# must see. BULLET_INCLUDE_DIRS there is relative to BULLET_ROOT_DIR.
find_file(COBUILD_BULLET_CONFIG BulletConfig-float64.cmake
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/bullet /usr/lib/cmake/bullet
  REQUIRED)
include(${COBUILD_BULLET_CONFIG})
add_library(cobuild_bullet INTERFACE)
foreach(dir IN LISTS BULLET_INCLUDE_DIRS)
  if(IS_ABSOLUTE "${dir}")
    target_include_directories(cobuild_bullet SYSTEM INTERFACE "${dir}")
  else()
    target_include_directories(cobuild_bullet SYSTEM INTERFACE "${BULLET_ROOT_DIR}/${dir}")
  endif()
endforeach()
string(REPLACE "-D" "" _bullet_defs "${BULLET_DEFINITIONS}")
target_compile_definitions(cobuild_bullet INTERFACE ${_bullet_defs})
foreach(lib IN LISTS BULLET_LIBRARIES)
  find_library(_bullet_${lib} NAMES ${lib}
    PATHS "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}" REQUIRED NO_DEFAULT_PATH)
  target_link_libraries(cobuild_bullet INTERFACE ${_bullet_${lib}})
endforeach()
# HACD, the convex decomposition of Bullet's extras (libbullet-extras-dev),
# built with the same precision; its headers are under the Bullet include dir.
find_library(COBUILD_HACD_LIBRARY NAMES HACD-float64
  PATHS "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}" REQUIRED NO_DEFAULT_PATH)
target_link_libraries(cobuild_bullet INTERFACE ${COBUILD_HACD_LIBRARY})
add_library(cobuild::bullet ALIAS cobuild_bullet)
message(STATUS "Bullet ${BULLET_VERSION_STRING} (${BULLET_DEFINITIONS})")

# GLPK (libglpk-dev): the linear programme of the stability checks' static
# screen (engine/equilibrium.cc). Debian ships no CMake config for it.
find_path(COBUILD_GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(COBUILD_GLPK_LIBRARY glpk REQUIRED)
add_library(cobuild_glpk INTERFACE)
target_include_directories(cobuild_glpk SYSTEM INTERFACE "${COBUILD_GLPK_INCLUDE_DIR}")
target_link_libraries(cobuild_glpk INTERFACE "${COBUILD_GLPK_LIBRARY}")
add_library(cobuild::glpk ALIAS cobuild_glpk)
