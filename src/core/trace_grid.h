// trace_grid.h — how a cast's rays are scheduled: groups of neighbours as packets (or apart,
// where they are not coherent), rays in scan order, and a grid's bands of rows given to the
// threads and traced in blocks whose shape follows what the previous block hit. Part of trace.h
// (included there only, inside its instruction-set region).
#pragma once

#if !defined(SENSORSIM_TRACE_BEGIN)
#error "trace_grid.h is included by trace.h only"
#endif

namespace sensorsim {
namespace {

constexpr size_t kCastChunk = 256;     // consecutive rays stay together: scan order is coherent
constexpr size_t kSerialBelow = 2048;  // fewer rays than this: not worth starting threads

/// One cast's inputs: the scene, the caller's rays and interval, the outputs.
template <typename T>
struct Cast {
    const SceneView& sv;
    const T* origins;
    const T* directions;
    double t_min, t_max;
    const HitOutputs& out;
};

/// Ray i alone.
template <typename Simd, Kernel K, typename T>
SENSORSIM_INLINE void trace_one(const Cast<T>& c, size_t i) {
    Ray ray;
    Hit hit{};
    const bool found = load_ray(c.origins, c.directions, i, c.sv.anchor, c.t_min, c.t_max, ray) &&
                       trace<Simd, false, K>(c.sv, ray, hit);
    write_hit(c.sv, i, found, hit, c.out);
}

#if defined(__SSE2__)
/// The packet type of each variant: sixteen lanes in AVX2 (two of eight) and AVX-512, four in SSE2.
template <typename Simd>
using PacketLanes = typename LaneTypes<Simd>::Packet;

/// The W rays of a group, prepared; where the vector setups wrote a quad's float part into the
/// block only (in_block_only), its Rays lack it until unblock().
template <int W>
struct GroupRays {
    Ray rays[W];
    bool valid[W];
    bool all_valid = true;
#if defined(SENSORSIM_TRACE_AVX2)
    RayBlock<W> block;  // the same rays lane by lane, for the packet
    bool in_block_only[W / 4];
#endif
    void unblock() {
#if defined(SENSORSIM_TRACE_AVX2)
        for (int l = 0; l < W; ++l)
            if (in_block_only[l / 4]) block.get(l, rays[l]);
#endif
    }
};

/// Reads the W rays of a group, four consecutive ones from each of start[0 .. W / 4), four or
/// eight at a time in vector lanes where they allow it (trace_rays.h), else one by one.
template <typename T, int W>
SENSORSIM_INLINE void load_group(const Cast<T>& c, const size_t* start, GroupRays<W>& g) {
    const Vec3d anchor = c.sv.anchor;
#if defined(SENSORSIM_TRACE_AVX2)
    for (int q = 0; q < W; q += 4) {
#if defined(SENSORSIM_TRACE_AVX512)
        if (q % 8 == 0 && W - q >= 8 &&
            load_rays8(c.origins, c.directions, start[q / 4], start[q / 4 + 1], anchor, c.t_min, c.t_max, g.rays + q,
                       g.block, q)) {
            g.in_block_only[q / 4] = g.in_block_only[q / 4 + 1] = true;
            std::fill(g.valid + q, g.valid + q + 8, true);
            q += 4;
            continue;
        }
#endif
        g.in_block_only[q / 4] = load_rays4(c.origins, c.directions, start[q / 4], anchor, c.t_min, c.t_max, g.rays + q,
                                            g.block, q);
        if (g.in_block_only[q / 4]) {
            std::fill(g.valid + q, g.valid + q + 4, true);
        } else {
            for (int l = q; l < q + 4; ++l) {
                g.valid[l] = load_ray(c.origins, c.directions, start[l / 4] + static_cast<size_t>(l % 4), anchor, c.t_min,
                                      c.t_max, g.rays[l]);
                if (g.valid[l]) g.block.set(l, g.rays[l]);
            }
        }
    }
#else
    for (int l = 0; l < W; ++l)
        g.valid[l] = load_ray(c.origins, c.directions, start[l / 4] + static_cast<size_t>(l % 4), anchor, c.t_min,
                              c.t_max, g.rays[l]);
#endif
    for (int l = 0; l < W; ++l) g.all_valid = g.all_valid && g.valid[l];
}

/// The valid rays of a group that is not coherent as a whole: parts that are coherent by
/// themselves go as narrower packets (halving the width down to four rays); every other valid
/// ray is traced alone, interleaved with the rest.
template <typename Simd, Kernel K, int W>
SENSORSIM_INLINE void trace_apart(const SceneView& sv, const Ray* rays, const bool* valid, Hit* hits, bool* found) {
    bool alone[W];
    for (int l = 0; l < W; ++l) alone[l] = valid[l];
    auto packets_of = [&](auto lanes) {
        using P = decltype(lanes);
        constexpr int PW = P::kLanes;
        for (int h = 0; K == Kernel::Record && h + PW <= W; h += PW) {
            if (std::all_of(alone + h, alone + h + PW, [](bool b) { return b; }) && coherent(rays + h, PW)) {
                trace_packet<Simd, P>(sv, rays + h, packet_setup<P>(rays + h), hits + h, found + h);
                std::fill(alone + h, alone + h + PW, false);
            }
        }
    };
#if defined(SENSORSIM_TRACE_AVX2)
    if constexpr (W > 8) packets_of(F8{});
#endif
    if constexpr (W > 4) packets_of(F4{});
    constexpr int kAlone = W < 8 ? W : 8;  // walks interleaved at a time
    for (int h = 0; h < W; h += kAlone) trace_interleaved<Simd, K, kAlone>(sv, rays + h, alone + h, hits + h, found + h);
}

/// A group of as many rays as the variant's packet lanes, four consecutive ones from each of
/// start[0 .. W / 4): one packet when coherent as a whole (packets are written for the default
/// kernel only), else apart. The results go to the outputs and to hits and found.
template <typename Simd, Kernel K, typename T>
SENSORSIM_INLINE void trace_group(const Cast<T>& c, const size_t* start, Hit* hits, bool* found) {
    using V = PacketLanes<Simd>;
    constexpr int W = V::kLanes;
    GroupRays<W> g;
    load_group(c, start, g);
#if defined(SENSORSIM_TRACE_AVX2)
    const bool packet = K == Kernel::Record && g.all_valid && coherent<V>(g.block);
#else
    const bool packet = K == Kernel::Record && g.all_valid && coherent(g.rays, W);
#endif
    for (int l = 0; l < W; ++l) hits[l] = Hit{}, found[l] = false;
    if (packet) {
#if defined(SENSORSIM_TRACE_AVX2)
        trace_packet<Simd, V>(c.sv, g.rays, packet_setup<V>(g.block), hits, found);
#else
        trace_packet<Simd, V>(c.sv, g.rays, packet_setup<V>(g.rays), hits, found);
#endif
    } else {
        g.unblock();
        trace_apart<Simd, K, W>(c.sv, g.rays, g.valid, hits, found);
    }
    for (int l = 0; l < W; ++l) write_hit(c.sv, start[l / 4] + static_cast<size_t>(l % 4), found[l], hits[l], c.out);
}
#endif

/// Rays [b, e) in scan order: groups of W consecutive rays, the rest one by one.
template <typename Simd, Kernel K, typename T>
void trace_in_order(const Cast<T>& c, size_t b, size_t e) {
    size_t i = b;
#if defined(__SSE2__)
    constexpr int W = PacketLanes<Simd>::kLanes;
    Hit hits[W];
    bool found[W];
    for (; i + W <= e; i += W) {
        size_t start[W / 4];
        for (int q = 0; q < W / 4; ++q) start[q] = i + 4 * static_cast<size_t>(q);
        trace_group<Simd, K>(c, start, hits, found);
    }
#endif
    for (; i < e; ++i) trace_one<Simd, K>(c, i);
}

/// How spread out a packet's hits are, from the closest-hit distances of its rays (t, found): 0
/// when none hits, 1 when some hit and some miss, else the range of the distances over the
/// nearest: a stand-in for how much of the scene the packet's frustum swept.
template <int N>
inline float hit_spread(const float* t, const bool* found) {
    int hit_count = 0;
    float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
    for (int l = 0; l < N; ++l) {
        if (!found[l]) continue;
        ++hit_count;
        lo = std::min(lo, t[l]);
        hi = std::max(hi, t[l]);
    }
    if (hit_count == 0) return 0.0f;
    if (hit_count < N || !(lo > 0.0f)) return 1.0f;
    return (hi - lo) / lo;
}

/// The shape the next block of a grid takes, from the last block's hits (hits[g], found[g]: its
/// group g, traced as tiles or as runs): the other shape when its packets would have been
/// clearly tighter (kSwitch), else the same. Lane l of group g lies at row l / 4, column
/// 4 g + l % 4 of the block when traced as tiles, at row g, column l when traced as runs.
inline bool next_block_in_tiles(bool tiles, const Hit (&hits)[4][16], const bool (&found)[4][16]) {
    constexpr float kSwitch = 0.5f;
    float tile_t[4][16], run_t[4][16];
    bool tile_found[4][16], run_found[4][16];
    for (int g = 0; g < 4; ++g)
        for (int l = 0; l < 16; ++l) {
            const int row = tiles ? l / 4 : g, col = tiles ? 4 * g + l % 4 : l;
            tile_t[col / 4][4 * row + col % 4] = run_t[row][col] = hits[g][l].t;
            tile_found[col / 4][4 * row + col % 4] = run_found[row][col] = found[g][l];
        }
    float as_tiles = 0.0f, as_runs = 0.0f;
    for (int g = 0; g < 4; ++g) {
        as_tiles += hit_spread<16>(tile_t[g], tile_found[g]);
        as_runs += hit_spread<16>(run_t[g], run_found[g]);
    }
    return tiles ? !(as_runs < kSwitch * as_tiles) : as_tiles < kSwitch * as_runs;
}

#if defined(__SSE2__)
/// Band `band` (rows 4 band .. 4 band + 3) of a grid of `columns`, in blocks of 4 x 16 rays,
/// either as four tiles of 4 x 4 or as four runs of 16 along a row. Tiles are tighter where
/// surfaces face the sensor, runs where they are seen at grazing angles (the ground far away:
/// neighbours across rows hit far apart) or at an edge against the sky, so each block takes the
/// shape in which the previous block's rays would have made the tighter packets
/// (next_block_in_tiles): neighbouring blocks see nearly the same. Once in runs, up to kRunBlocks
/// blocks go at a time, row by row, so that each packet follows its neighbour along the row
/// while the nodes it needs are still in cache; the last of them decides. The shape changes only
/// which rays share a packet, never a result. The columns left over go in scan order.
template <typename Simd, Kernel K, typename T>
void trace_band(const Cast<T>& c, size_t columns, size_t band) {
    static_assert(PacketLanes<Simd>::kLanes == 16, "blocks of four groups of sixteen");
    constexpr size_t kRunBlocks = 16;  // runs: up to 256 columns at a time, row by row
    Hit hits[4][16];
    bool found[4][16];
    const size_t row0 = 4 * band;
    bool tiles = true;
    size_t c0 = 0;
    while (c0 + 16 <= columns) {
        const size_t blocks = tiles ? 1 : std::min(kRunBlocks, (columns - c0) / 16);
        for (int g = 0; g < 4; ++g) {
            for (size_t k = 0; k < blocks; ++k) {
                size_t start[4];
                for (int q = 0; q < 4; ++q)
                    start[q] = tiles ? (row0 + q) * columns + c0 + 4 * g            // tile g: 4 rows x 4
                                     : (row0 + g) * columns + c0 + 16 * k + 4 * q;  // run g: row g
                trace_group<Simd, K>(c, start, hits[g], found[g]);
            }
        }
        c0 += 16 * (blocks - 1);  // hits hold the last block's; its 16 are added below
        tiles = next_block_in_tiles(tiles, hits, found);
        c0 += 16;
    }
    for (size_t r = row0; r < row0 + 4; ++r) trace_in_order<Simd, K>(c, r * columns + c0, (r + 1) * columns);
}
#endif

/// The closest hits of n rays; columns > 0: they are a row-major grid of that many columns.
template <typename Simd, Kernel K, typename T>
void cast_rays(const SceneView& sv, const T* origins, const T* directions, size_t n,
               [[maybe_unused]] size_t columns,  // (the scalar build has no grid path)
               double t_min, double t_max, const HitOutputs& out, int threads) {
    const Cast<T> c{sv, origins, directions, t_min, t_max, out};
#if defined(__SSE2__)
    if constexpr (PacketLanes<Simd>::kLanes == 16) {
        const size_t rows = columns > 0 ? n / columns : 0;
        if (columns >= 16 && rows >= 4 && n >= kSerialBelow) {
            // A grid (a sweep's beams x columns, a frame's pixels): bands of four rows go to the threads.
            const size_t bands = rows / 4;
            parallel_for(bands, threads, 1, [&](size_t b, size_t e) {
                for (size_t band = b; band < e; ++band) trace_band<Simd, K>(c, columns, band);
            });
            trace_in_order<Simd, K>(c, 4 * bands * columns, n);  // the rows left over, and rays beyond the last whole row
            return;
        }
    }
#endif
    parallel_for(n, n < kSerialBelow ? 1 : threads, kCastChunk,
                 [&](size_t b, size_t e) { trace_in_order<Simd, K>(c, b, e); });
}

/// Whether each of n rays hits anything within its interval.
template <typename Simd, Kernel K, typename T>
void occluded_rays(const SceneView& sv, const T* origins, const T* directions, size_t n, double t_min, double t_max,
                   uint8_t* out, int threads) {
    parallel_for(n, n < kSerialBelow ? 1 : threads, kCastChunk, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            Ray ray;
            Hit hit{};
            out[i] = (load_ray(origins, directions, i, sv.anchor, t_min, t_max, ray) && trace<Simd, true, K>(sv, ray, hit))
                         ? 1
                         : 0;
        }
    });
}

}  // namespace
}  // namespace sensorsim
