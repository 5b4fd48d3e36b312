#pragma once
// One block of memory reused for arrays needed one after another, such as a projection's sort
// scratch and then its target bins: the second needs the memory only once the first is dead, so
// a thread holds the larger of the two instead of both (docs/bench.md, "Memory").
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>

namespace fsot {

class ScratchBlock {
  public:
    // At least `bytes` of room (contents lost when it grows). Reserve for every use of a round
    // first: a block that grows between uses leaves the smaller one behind as a hole in the heap,
    // still resident.
    void reserve(std::size_t bytes) {
        const std::size_t units = (bytes + sizeof(Unit) - 1) / sizeof(Unit);
        if (units <= capacity_) return;
        storage_.reset();  // free the old block first: both at once would double the peak
        storage_.reset(new Unit[units]);  // uninitialised: pages are touched when used
        capacity_ = units;
    }

    // Room for `count` objects of trivial type T at `offset` bytes into the block, which must
    // hold them (reserve() first), contents undefined: several arrays side by side.
    template <typename T>
    T* place(std::size_t offset, std::size_t count) {
        static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
        static_assert(alignof(T) <= alignof(Unit));
        T* p = at<T>(offset);
        for (std::size_t i = 0; i < count; ++i) new (p + i) T;  // starts their lifetimes; no code
        return p;
    }

    // The objects that place<T>() put at `offset` (or that were written there since).
    template <typename T>
    T* at(std::size_t offset) const {
        return reinterpret_cast<T*>(reinterpret_cast<unsigned char*>(storage_.get()) + offset);
    }

  private:
    using Unit = std::max_align_t;
    std::unique_ptr<Unit[]> storage_;
    std::size_t capacity_ = 0;
};

}  // namespace fsot
