#include "runtime/fixed_vertex.h"

#include "runtime/window_rows.h"

namespace spectrast::runtime {
namespace {

double abs_d(double v) {
  return v < 0 ? -v : v;
}

// Nearest integer, halves away from zero: exact for |v| < 2^52.
double round_d(double v) {
  return v < 0 ? -__builtin_floor(-v + 0.5) : __builtin_floor(v + 0.5);
}

// The largest e <= 62 (at least -62) with sum_j |c_j| 2^e <= 2^31 - 4 and |c_3| 2^(e+16) <=
// 2^61 - 2^10 (room for the rounding of each), and the row at it.
FixedRow fixed_row(const double c[4]) {
  const double sum = abs_d(c[0]) + abs_d(c[1]) + abs_d(c[2]);
  const double t = abs_d(c[3]) * 65536.0;
  int e = 62;
  double scale = 4611686018427387904.0;  // 2^62
  while (e > -62 && (sum * scale > 2147483644.0 || t * scale > 2305843009213692928.0 - 1024.0)) {
    --e;
    scale *= 0.5;
  }
  FixedRow row;
  for (int j = 0; j < 3; ++j) row.a[j] = int32_t(round_d(c[j] * scale));
  row.t = int64_t(round_d(c[3] * scale * 65536.0));
  row.e = e;
  return row;
}

}  // namespace

FixedWindowTransform fixed_window_transform(const float m[4][4], int32_t width, int32_t height) {
  double rows[4][4];
  window_rows(m, width, height, rows);
  FixedWindowTransform f;
  for (int r = 0; r < 4; ++r) f.row[r] = fixed_row(rows[r]);
  return f;
}

}  // namespace spectrast::runtime
