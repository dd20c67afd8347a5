// face_table.h — the mesh's faces as the watertight fallback reads them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sensorsim {

/// Three vertex indices a triangle. Meshes of at most 2^21 vertices (every mesh up to about
/// four million triangles) keep them packed, 21 bits each, in one 64-bit word: 8 bytes a
/// triangle instead of 12, which with leaves of fewer records keeps a scene under 80 bytes a
/// triangle. Larger meshes keep three 32-bit indices.
class FaceTable {
public:
    static constexpr size_t kPackedVertices = size_t{1} << 21;

    /// faces: nf x 3 indices, each in [0, nv) (checked by the caller).
    void assign(const int32_t* faces, size_t nf, size_t nv) {
        packed_.clear();
        wide_.clear();
        if (nv <= kPackedVertices) {
            packed_.resize(nf);
            for (size_t i = 0; i < nf; ++i) {
                const int32_t* f = faces + 3 * i;
                packed_[i] = static_cast<uint64_t>(static_cast<uint32_t>(f[0])) |
                             (static_cast<uint64_t>(static_cast<uint32_t>(f[1])) << 21) |
                             (static_cast<uint64_t>(static_cast<uint32_t>(f[2])) << 42);
            }
        } else {
            wide_.assign(faces, faces + 3 * nf);
        }
    }

    /// The vertex indices of triangle prim.
    std::array<uint32_t, 3> operator[](uint32_t prim) const {
        if (!packed_.empty()) {
            constexpr uint64_t kMask = (uint64_t{1} << 21) - 1;
            const uint64_t w = packed_[prim];
            return {static_cast<uint32_t>(w & kMask), static_cast<uint32_t>((w >> 21) & kMask),
                    static_cast<uint32_t>(w >> 42)};
        }
        const int32_t* f = wide_.data() + 3 * static_cast<size_t>(prim);
        return {static_cast<uint32_t>(f[0]), static_cast<uint32_t>(f[1]), static_cast<uint32_t>(f[2])};
    }

    size_t bytes() const { return packed_.size() * sizeof(uint64_t) + wide_.size() * sizeof(int32_t); }

private:
    std::vector<uint64_t> packed_;
    std::vector<int32_t> wide_;
};

}  // namespace sensorsim
