#pragma once
// Building x2u by inverting each medial cell's map over the voxels it covers (exact and
// parallel), instead of the seed's rasterized onion skins (Program 6): a cell between two rows
// and two spokes maps (a, b, t) in [0,1]^2 x [0,2] to the world, bilinear in (a, b) along the
// tails and the tips and linear in t; Newton's method inverts it at each voxel centre.
#include <functional>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "runtime/model/medial.h"
#include "runtime/model/volume.h"

namespace mgr {

// Whole pages from mmap (huge pages advised); throws std::bad_alloc.
void* allocatePages(std::size_t bytes);
void freePages(void* p, std::size_t bytes);

// Memory for a grid's per-voxel arrays: fresh pages from the kernel, already zero, so a new
// array costs no pass over it and a page is first touched by the worker that writes it;
// in huge pages where the kernel allows (a 256^3 grid's t is 32 of them, not 16 384).
template <class T> struct FreshPages {
    using value_type = T;
    FreshPages() = default;
    template <class U> FreshPages(const FreshPages<U>&) {}
    T* allocate(std::size_t n) { return static_cast<T*>(allocatePages(n * sizeof(T))); }
    void deallocate(T* p, std::size_t n) { freePages(p, n * sizeof(T)); }
    // New elements stay as the pages came: zero.
    template <class U> void construct(U*) {}
    template <class U, class... A> void construct(U* p, A&&... a) { ::new (static_cast<void*>(p)) U(std::forward<A>(a)...); }
    friend bool operator==(const FreshPages&, const FreshPages&) { return true; }
};

// Per voxel of the grid: the best (smallest t) candidate so far, kept in the catalog's x2u
// layout as it is found (runtime/model/catalog.h: u, q, s and the object id as 4 x uint16).
struct X2UGrid {
    Geometry geometry;
    Volume x2u;  // u, q, s written by rasterize(); object id and the uncovered voxels by finish()
    std::vector<std::uint16_t, FreshPages<std::uint16_t>> object;  // 0 where no object reaches
    std::vector<float, FreshPages<float>> t;  // [0, 2] where object is not 0; 0 elsewhere

    explicit X2UGrid(const Geometry& g);
};

struct RasterStats {
    size_t cells = 0, tested = 0, written = 0;
};

// Adds one object; where collars overlap the smaller t wins (seed L2822-2827).
// `onLayer` is called four times, as each quarter of the work is done (for a progress bar),
// never from two threads at once. Call finish() once every object is in.
RasterStats rasterize(const MedialModel& model, std::uint16_t objectId, int density, X2UGrid& grid,
                      const std::function<void()>& onLayer = {});

// Completes the grid's x2u once every object is in: the object ids, and s = 1 (t = 2, the
// collar's edge) where none reaches, so that trilinear samples next to such voxels lean outward,
// never into an object. Labels `objects` (U8 or U16, zero) with the object where t <= 1.
void finish(X2UGrid& grid, Labels& objects);

// x2u of one model at exact points (the grid above samples it at voxel centres).
class ModelInverse {
public:
    struct UVT {
        float u = 0, v = 0, t = 3;  // t = 3: outside the collar
    };
    ModelInverse(const MedialModel& model, int density);
    ~ModelInverse();
    UVT at(const glm::vec3& world) const;

private:
    struct Cells;
    std::unique_ptr<Cells> cells_;
};

}  // namespace mgr
