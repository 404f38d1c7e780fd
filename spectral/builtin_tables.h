// Spectral tables compiled into the binary, for firmware that has no file system: generated at
// build time by tools/gen_builtin_tables.cpp from the same colord-data CGATS files and
// data/metals CSVs the host loads (never typed in). Which spectra are included is the CMake list
// SPECTRAST_BUILTIN_SPECTRA; the observer is always there.
#pragma once

#include "spectral/observer.h"
#include "spectral/spectrum.h"

namespace spectrast::spectral::builtin {

struct NamedTable {
  const char* name;  // "CIE-D65", "CIE-TCS07", "Au.n", "Au.k"
  TableView table;
};

const Observer& cie1931();
// nullptr when the build did not include it.
const TableView* find(const char* name);
uint32_t table_count();
const NamedTable& table(uint32_t i);

}  // namespace spectrast::spectral::builtin
