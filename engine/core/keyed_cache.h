// A small thread-safe cache of the last few results by key, for ground truths that several
// steps of a sweep point share (reference renders, per-pixel truths, reference BVHs).
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>

namespace voxlab {

/// @brief Holds the last `capacity` values by key. A hit returns the same object (so results
/// are deterministic); a miss calls make() outside the lock; make() returns a V, or a
/// std::shared_ptr<const V> for types that cannot be moved.
template <class V>
class KeyedCache {
 public:
  explicit KeyedCache(size_t capacity = 8) : capacity_(capacity) {}

  template <class Make>
  std::shared_ptr<const V> get(const std::string& key, Make&& make) {
    {
      std::lock_guard<std::mutex> l(mu_);
      for (const auto& [k, v] : entries_)
        if (k == key) return v;
    }
    std::shared_ptr<const V> v;
    if constexpr (std::is_convertible_v<decltype(make()), std::shared_ptr<const V>>) v = make();
    else v = std::make_shared<const V>(make());
    std::lock_guard<std::mutex> l(mu_);
    entries_.emplace_back(key, v);
    if (entries_.size() > capacity_) entries_.pop_front();
    return v;
  }

 private:
  size_t capacity_;
  std::mutex mu_;
  std::deque<std::pair<std::string, std::shared_ptr<const V>>> entries_;
};

}  // namespace voxlab
