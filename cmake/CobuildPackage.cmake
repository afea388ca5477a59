# Installing cobuild (cmake --install) and packaging it (cpack: a .deb).
# The prefix gets the cobuild binary, the libraries with their headers
# (include/cobuild/models/..., included as "models/world.h"), the shipped
# worlds, and a CMake package: find_package(cobuild) gives cobuild::models,
# cobuild::controller, cobuild::engine, cobuild::render, cobuild::worlds,
# cobuild::cobuild (the binary) and cobuild_add_stability_test()
# (cmake/CobuildStabilityTest.cmake; docs/CI.md).
include(CMakePackageConfigHelpers)

set(_cobuild_libraries models controller engine render worlds)
foreach(lib IN LISTS _cobuild_libraries)
  set_target_properties(cobuild_${lib} PROPERTIES EXPORT_NAME ${lib})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${lib}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cobuild/${lib}
    FILES_MATCHING PATTERN "*.h")
endforeach()
set_target_properties(cobuild_flags PROPERTIES EXPORT_NAME flags)
set_target_properties(cobuild_bullet PROPERTIES EXPORT_NAME bullet)
set_target_properties(cobuild_glpk PROPERTIES EXPORT_NAME glpk)
install(TARGETS cobuild_flags cobuild_bullet cobuild_glpk cobuild_models cobuild_controller cobuild_engine
                cobuild_render cobuild_worlds cobuild
  EXPORT cobuildTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py DESTINATION ${CMAKE_INSTALL_DATADIR}/cobuild)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cobuild/worlds
  PATTERN "generators" EXCLUDE PATTERN "CMakeLists.txt" EXCLUDE)

set(_cobuild_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cobuild)
install(EXPORT cobuildTargets NAMESPACE cobuild:: DESTINATION ${_cobuild_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cobuildConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cobuildConfig.cmake
  INSTALL_DESTINATION ${_cobuild_cmake_dir}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cobuildConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cobuildConfig.cmake ${PROJECT_BINARY_DIR}/cobuildConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/CobuildStabilityTest.cmake
  DESTINATION ${_cobuild_cmake_dir})

# cpack -G DEB in the build folder: cobuild_VERSION_amd64.deb. It holds
# static libraries and headers too, so it depends on the -dev packages a
# project that links them needs (and that the binary's shared libraries
# come with).
set(CPACK_PACKAGE_NAME cobuild)
set(CPACK_PACKAGE_VENDOR "cobuild")
set(CPACK_PACKAGE_CONTACT "cobuild maintainers <cobuild@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Physics-backed simulator for teams of robots that build structures")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libbullet-dev, libbullet-extras-dev, libeigen3-dev, libassimp-dev, libosmesa6-dev, libyaml-cpp-dev, libpng-dev, libglpk-dev")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
include(CPack)
