// ray_rows.cpp — the row copies of ray_rows.h on the thread pool.
#include "ray_rows.h"

#include "parallel_for.h"

namespace sensorsim {
namespace {

// Rows per work item: a few pages of output each, so two cores share a copy evenly.
constexpr size_t kChunk = 16384;

}  // namespace

void rotate_rows(const double* rows, size_t n, const double m[9], double* out, int threads) {
    const double c[9] = {m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]};
    parallel_for(n, threads, kChunk, [&](size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) {
            const double* v = rows + 3 * k;
            double* o = out + 3 * k;
            for (int j = 0; j < 3; ++j) o[j] = (v[0] * c[j] + v[1] * c[3 + j]) + v[2] * c[6 + j];
        }
    });
}

void take_rows(const double* rows, const int64_t* index, size_t n, double* out, int threads) {
    parallel_for(n, threads, kChunk, [&](size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) {
            const double* v = rows + 3 * static_cast<size_t>(index[k]);
            double* o = out + 3 * k;
            o[0] = v[0];
            o[1] = v[1];
            o[2] = v[2];
        }
    });
}

void repeat_row(const double row[3], size_t n, double* out, int threads) {
    const double r0 = row[0], r1 = row[1], r2 = row[2];
    parallel_for(n, threads, kChunk, [&](size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) {
            double* o = out + 3 * k;
            o[0] = r0;
            o[1] = r1;
            o[2] = r2;
        }
    });
}

}  // namespace sensorsim
