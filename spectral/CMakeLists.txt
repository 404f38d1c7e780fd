# spectral/: spectra, observer, materials, colour and the shading kernels. Freestanding.
add_library(spectrast_spectral STATIC bake.cpp color_space.cpp frame_plan.cpp observer.cpp rgb_uplift.cpp spectrum.cpp
            texture.cpp texture_kd.cpp
            fixed/prepare.cpp fixed/fixed_plan.cpp fixed/power_table.cpp)
target_include_directories(spectrast_spectral PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spectrast>)
target_link_libraries(spectrast_spectral PRIVATE $<BUILD_INTERFACE:spectrast_warnings>
                      $<BUILD_INTERFACE:spectrast_freestanding>)
add_library(spectrast::spectral ALIAS spectrast_spectral)

add_library(spectrast_spectral_freestanding_check STATIC bake.cpp color_space.cpp frame_plan.cpp observer.cpp rgb_uplift.cpp
            texture.cpp texture_kd.cpp
            spectrum.cpp fixed/prepare.cpp fixed/fixed_plan.cpp fixed/power_table.cpp)
target_include_directories(spectrast_spectral_freestanding_check PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(spectrast_spectral_freestanding_check PRIVATE -ffreestanding
                       -fno-asynchronous-unwind-tables)
target_link_libraries(spectrast_spectral_freestanding_check PRIVATE spectrast_warnings
                      spectrast_freestanding)
