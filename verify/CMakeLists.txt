# verify/: what checks the renderer against its independent truths and is shipped to users as
# commands (spectrast stability, spectrast report): the stiff and extreme cases, the accuracy
# report of error against run time, and a frame's error against a reference frame.
add_library(spectrast_verify STATIC stability.cpp stability_range.cpp stability_dome.cpp accuracy_report.cpp
            frame_error.cpp)
target_include_directories(spectrast_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectrast_verify PUBLIC spectrast_scene PRIVATE spectrast_warnings)
