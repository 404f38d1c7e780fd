# Host tools that run during the build.
add_executable(gen_builtin_tables gen_builtin_tables.cpp)
target_link_libraries(gen_builtin_tables PRIVATE spectrast_platform spectrast_warnings)

# The spectra compiled into firmware (and into the host build, which tests them against the files).
set(SPECTRAST_BUILTIN_SPECTRA
    CIE-A CIE-C CIE-D50 CIE-D55 CIE-D65 CIE-D93 CIE-E CIE-F1 CIE-F2 CIE-F3 CIE-F4 CIE-F5 CIE-F6
    CIE-F7 CIE-F8 CIE-F9 CIE-F10 CIE-F11 CIE-F12
    CIE-TCS01 CIE-TCS02 CIE-TCS03 CIE-TCS04 CIE-TCS05 CIE-TCS06 CIE-TCS07 CIE-TCS08 CIE-TCS09
    CIE-TCS10 CIE-TCS11 CIE-TCS12 CIE-TCS13 CIE-TCS14 CIE-TCS15 Au Ag Cu Al
    CACHE STRING "Spectra generated into spectral/builtin_tables")
set(SPECTRAST_COLORD_DIR /usr/share/colord CACHE PATH "Where colord-data's CGATS files are")

set(generated ${PROJECT_BINARY_DIR}/generated/builtin_tables.cpp)
file(GLOB colord_inputs ${SPECTRAST_COLORD_DIR}/cmf/*.cmf ${SPECTRAST_COLORD_DIR}/illuminant/*.sp
     ${SPECTRAST_COLORD_DIR}/ref/*.sp)
file(GLOB metal_inputs ${PROJECT_SOURCE_DIR}/data/metals/*.csv)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/generated
  COMMAND gen_builtin_tables ${SPECTRAST_COLORD_DIR} ${PROJECT_SOURCE_DIR}/data/metals ${generated}
          ${SPECTRAST_BUILTIN_SPECTRA}
  DEPENDS gen_builtin_tables ${colord_inputs} ${metal_inputs}
  COMMENT "Generating builtin spectral tables from colord-data and data/metals"
  VERBATIM)
add_library(spectrast_builtin_tables STATIC ${generated})
target_include_directories(spectrast_builtin_tables PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spectrast>)
target_link_libraries(spectrast_builtin_tables PUBLIC spectrast_spectral
                      PRIVATE $<BUILD_INTERFACE:spectrast_freestanding>)
add_library(spectrast::builtin_tables ALIAS spectrast_builtin_tables)

# The firmware component's asset packs (runtime/asset_format.h).
find_package(meshoptimizer REQUIRED)
add_library(spectrast_packer STATIC asset_packer.cpp pack_spectra.cpp)
target_link_libraries(spectrast_packer PUBLIC spectrast_scene spectrast_runtime
                      PRIVATE meshoptimizer::meshoptimizer spectrast_warnings)
add_executable(pack_assets pack_assets.cpp)
target_link_libraries(pack_assets PRIVATE spectrast_packer spectrast_cli spectrast_version
                      spectrast_warnings)

add_executable(bake_firmware_scene bake_firmware_scene.cpp)
target_link_libraries(bake_firmware_scene PRIVATE spectrast_cli spectrast_packer spectrast_warnings)
