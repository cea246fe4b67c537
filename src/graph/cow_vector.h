// A copy-on-write vector made of immutable chunks: copying it shares every chunk (O(n / kChunk)
// pointer copies), appending or replacing an element rebuilds only the chunk it lives in.
// Chunks are never modified after they are published, so copies held by other threads stay
// valid and race-free without any reference-count tricks. Used for the snapshots of the
// manifold graph (graph.h).
#pragma once

#include <cassert>
#include <cstddef>
#include <memory>
#include <vector>

namespace manifold::graph {

template <typename T>
class CowVector {
 public:
  static constexpr std::size_t kChunk = 64;

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& operator[](std::size_t i) const {
    assert(i < size_);
    return (*chunks_[i / kChunk])[i % kChunk];
  }

  void PushBack(T value) {
    if (size_ % kChunk == 0) {
      auto chunk = std::make_shared<std::vector<T>>();
      chunk->reserve(kChunk);
      chunk->push_back(std::move(value));
      chunks_.push_back(std::move(chunk));
    } else {
      auto chunk = std::make_shared<std::vector<T>>(*chunks_.back());
      chunk->push_back(std::move(value));
      chunks_.back() = std::move(chunk);
    }
    ++size_;
  }

  // Replaces element i (rebuilds its chunk).
  void Set(std::size_t i, T value) {
    assert(i < size_);
    auto& slot = chunks_[i / kChunk];
    auto chunk = std::make_shared<std::vector<T>>(*slot);
    (*chunk)[i % kChunk] = std::move(value);
    slot = std::move(chunk);
  }

  // Rewrites every element for which `fn(T&)` returns true; chunks with no change are kept.
  template <typename Fn>
  void Update(Fn&& fn) {
    for (auto& slot : chunks_) {
      std::shared_ptr<std::vector<T>> copy;
      for (std::size_t k = 0; k < slot->size(); ++k) {
        T value = (*slot)[k];
        if (!fn(value)) continue;
        if (!copy) copy = std::make_shared<std::vector<T>>(*slot);
        (*copy)[k] = std::move(value);
      }
      if (copy) slot = std::move(copy);
    }
  }

  template <typename Fn>
  void ForEach(Fn&& fn) const {
    for (const auto& chunk : chunks_)
      for (const T& value : *chunk) fn(value);
  }

 private:
  std::vector<std::shared_ptr<const std::vector<T>>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace manifold::graph
