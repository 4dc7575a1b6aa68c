// id → position in a per-tick listing (TeamView::robots, a team of Members), built once per
// tick in O(N) so that per-robot lookups cost O(1) instead of a linear scan each (which made
// every per-robot lookup loop O(N²)). Like index_of: the first position of an id wins.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <unordered_map>
#include <vector>

namespace hunt::bcsla {

class IdIndex {
 public:
  IdIndex() = default;
  // `id_of(element)` gives an element's id.
  template <class T, class IdOf>
  IdIndex(const std::vector<T>& items, IdOf id_of) {
    if (items.empty()) return;
    int lo = id_of(items.front()), hi = lo;
    for (const T& t : items) {
      lo = std::min(lo, id_of(t));
      hi = std::max(hi, id_of(t));
    }
    // Robot ids are small positive integers in practice: a dense table then, else a hash map.
    const long long span = static_cast<long long>(hi) - lo + 1;
    if (span <= 4 * static_cast<long long>(items.size()) + 64) {
      lo_ = lo;
      dense_.assign(static_cast<std::size_t>(span), kNone);
      for (std::size_t k = items.size(); k-- > 0;) dense_[slot(id_of(items[k]))] = k;
    } else {
      sparse_.reserve(items.size());
      for (std::size_t k = 0; k < items.size(); ++k) sparse_.emplace(id_of(items[k]), k);
    }
  }

  std::optional<std::size_t> find(int id) const {
    if (!dense_.empty()) {
      if (id < lo_ || static_cast<long long>(id) - lo_ >= static_cast<long long>(dense_.size()))
        return std::nullopt;
      const std::size_t k = dense_[slot(id)];
      return k == kNone ? std::nullopt : std::optional<std::size_t>(k);
    }
    const auto it = sparse_.find(id);
    return it == sparse_.end() ? std::nullopt : std::optional<std::size_t>(it->second);
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t slot(int id) const {
    return static_cast<std::size_t>(static_cast<long long>(id) - lo_);
  }
  int lo_ = 0;
  std::vector<std::size_t> dense_;
  std::unordered_map<int, std::size_t> sparse_;
};

}  // namespace hunt::bcsla
