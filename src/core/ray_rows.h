// ray_rows.h — the bulk copies ray generation makes of (n, 3) double rows: turned by a matrix,
// gathered in another order, or one row repeated. Plain copies and the same double arithmetic
// as the NumPy code they stand in for (sensorsim/sensors/pose.py rotate_rows, np.take), so the
// results are the same bits; they only run on the thread pool.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sensorsim {

/// out (n, 3) = rows (n, 3) @ m (3, 3, row-major): out_j = (v0 m0j + v1 m1j) + v2 m2j, summed
/// left to right as rotate_rows does. NaN propagates. out must not overlap rows.
void rotate_rows(const double* rows, size_t n, const double m[9], double* out, int threads);

/// out[k] = rows[index[k]] for k < n (3 doubles each); every index must lie within rows.
void take_rows(const double* rows, const int64_t* index, size_t n, double* out, int threads);

/// out[k] = row for k < n.
void repeat_row(const double row[3], size_t n, double* out, int threads);

}  // namespace sensorsim
