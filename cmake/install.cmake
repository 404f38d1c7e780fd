# cmake --install: the freestanding libraries with their headers, a CMake package
# (find_package(spectrast): spectrast::raster, spectrast::spectral, spectrast::runtime,
# spectrast::builtin_tables) and a pkg-config file; on a host build also the programs and the data
# they read (share/spectrast, found relative to the programs: platform/install_paths.h).
include(CMakePackageConfigHelpers)

set(spectrast_exported spectrast_raster spectrast_spectral spectrast_runtime)
foreach(optional spectrast_builtin_tables spectrast_raster_runtime)  # runtime/CMakeLists.txt
  if(TARGET ${optional})
    list(APPEND spectrast_exported ${optional})
  endif()
endforeach()
foreach(t ${spectrast_exported})
  string(REPLACE "spectrast_" "" name ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${name})
endforeach()
install(TARGETS ${spectrast_exported} EXPORT spectrastTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir raster spectral spectral/fixed runtime)
  file(GLOB headers ${PROJECT_SOURCE_DIR}/${dir}/*.h)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spectrast/${dir})
endforeach()

set(spectrast_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/spectrast)
install(EXPORT spectrastTargets NAMESPACE spectrast:: DESTINATION ${spectrast_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/spectrastConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/spectrastConfig.cmake
                              INSTALL_DESTINATION ${spectrast_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/spectrastConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/spectrastConfig.cmake
              ${PROJECT_BINARY_DIR}/spectrastConfigVersion.cmake
        DESTINATION ${spectrast_cmake_dir})

# pkg-config: the same libraries, in link order, and the tile size the headers must see.
set(SPECTRAST_PC_LIBS "-lspectrast_runtime -lspectrast_raster -lspectrast_spectral")
if(TARGET spectrast_builtin_tables)
  string(APPEND SPECTRAST_PC_LIBS " -lspectrast_builtin_tables -lspectrast_spectral")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/spectrast.pc.in ${PROJECT_BINARY_DIR}/spectrast.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/spectrast.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(NOT SPECTRAST_HOST_TOOLS)
  return()
endif()
install(TARGETS spectrast spectrast-sim spectrast-board pack_assets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(spectrast_data ${CMAKE_INSTALL_DATADIR}/spectrast)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/metals DESTINATION ${spectrast_data}/data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${spectrast_data}/scenes)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_report.py DESTINATION ${spectrast_data}/scripts)
file(GLOB board_profiles ${PROJECT_SOURCE_DIR}/boards/*.json)
install(FILES ${board_profiles} DESTINATION ${spectrast_data}/boards)
