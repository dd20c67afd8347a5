// pcg64.h — NumPy's PCG64 bit generator, so that native code can draw the very numbers a
// numpy.random.Generator(PCG64) would.
//
// M. E. O'Neill, "PCG: A Family of Simple Fast Space-Efficient Statistically Good Algorithms
// for Random Number Generation", HMC-CS-2014-0905: a 128-bit LCG (NumPy's multiplier and the
// stream's odd increment) stepped before each output, whose output is XSL-RR (the high and low
// halves xor-ed, rotated right by the top 6 bits). NumPy's random() double is the top 53 bits of
// one output times 2^-53 (numpy/random/src/pcg64/pcg64.h, next_double in distributions.c).
// Jumping ahead is Brown's "Random Number Generation with Arbitrary Strides" (1994), O(log n).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sensorsim {

struct Pcg64 {  // 32 bytes
    unsigned __int128 state = 0;
    unsigned __int128 inc = 1;  // odd

    static constexpr unsigned __int128 kMultiplier =
        (static_cast<unsigned __int128>(2549297995355413924ULL) << 64) | 4865540595714422341ULL;

    uint64_t next64() {
        state = state * kMultiplier + inc;
        const uint64_t x = static_cast<uint64_t>(state >> 64) ^ static_cast<uint64_t>(state);
        const unsigned rot = static_cast<unsigned>(state >> 122);
        return (x >> rot) | (x << ((64u - rot) & 63u));
    }

    /// A double in [0, 1): what Generator.random() returns for the same state.
    double next_double() { return static_cast<double>(next64() >> 11) * (1.0 / 9007199254740992.0); }

    /// out[i] = next_double() for i < count, and the state after them: the same numbers, drawn
    /// as four interleaved runs from jumped copies of the state, because each step depends on
    /// the last (a 128-bit multiply) and one run at a time leaves the multiplier idle.
    void fill(double* out, size_t count) {
        constexpr size_t kRuns = 4;
        const size_t part = count / kRuns;
        Pcg64 runs[kRuns];
        for (size_t r = 0; r < kRuns; ++r) {
            runs[r] = *this;
            runs[r].advance(static_cast<uint64_t>(r * part));
        }
        for (size_t i = 0; i < part; ++i)
            for (size_t r = 0; r < kRuns; ++r) out[r * part + i] = runs[r].next_double();
        Pcg64 tail = runs[kRuns - 1];
        for (size_t i = kRuns * part; i < count; ++i) out[i] = tail.next_double();
        *this = tail;
    }

    /// The state after `delta` more outputs (as if next64 had been called delta times).
    void advance(uint64_t delta) {
        unsigned __int128 mult = kMultiplier, plus = inc, acc_mult = 1, acc_plus = 0;
        while (delta > 0) {
            if (delta & 1u) {
                acc_mult *= mult;
                acc_plus = acc_plus * mult + plus;
            }
            plus = (mult + 1) * plus;
            mult *= mult;
            delta >>= 1;
        }
        state = acc_mult * state + acc_plus;
    }
};
static_assert(sizeof(Pcg64) == 32, "two 128-bit words");

}  // namespace sensorsim
