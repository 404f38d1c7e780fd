// Where a program finds the data it ships with (the metals' optical constants, the accuracy
// scenes, the report's plot script): installed, in PREFIX/share/spectrast beside the program's
// PREFIX/bin; run from a build tree, in the source tree it was built from. Nothing depends on
// the working directory.
#pragma once

#include <string>

namespace spectrast::platform {

// The folder holding data/metals, scenes/accuracy and scripts/plot_report.py:
//   1. $SPECTRAST_DATA_DIR when set (a relocated or partial install);
//   2. DIR/../share/spectrast, DIR the folder of the running program (/proc/self/exe), when it
//      holds data/metals;
//   3. the source tree the program was built from, when it still exists;
//   4. else the path of 2, so that an error names where the data was expected.
std::string data_dir();

// The installed form of 2 for a program at `program` (a path): PROGRAM_DIR/../share/spectrast.
std::string installed_data_dir(const std::string& program);

}  // namespace spectrast::platform
