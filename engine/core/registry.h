// A generic registry of entries keyed by a string id.
//
// Recognizers, relations, whole-object tests, distribution kinds, sensor models and CLI
// commands are all looked up by id in a Registry instead of a closed switch. Iteration
// is in id order, so anything generated from a registry (schemas, help text) is
// deterministic.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fclass {

template <typename Entry>
class Registry {
 public:
  /// Adds `entry` under `id`. Throws std::logic_error when the id is already taken:
  /// two built-ins sharing an id is a programming error, not user input.
  void add(const std::string& id, Entry entry) {
    auto [it, inserted] = entries_.emplace(id, std::move(entry));
    if (!inserted) throw std::logic_error("duplicate registry id '" + id + "'");
  }

  /// The entry registered under `id`, or nullptr.
  const Entry* find(const std::string& id) const {
    auto it = entries_.find(id);
    return it == entries_.end() ? nullptr : &it->second;
  }

  bool contains(const std::string& id) const { return entries_.count(id) != 0; }

  /// All ids, sorted.
  std::vector<std::string> ids() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& [id, entry] : entries_) out.push_back(id);
    return out;
  }

  size_t size() const { return entries_.size(); }
  auto begin() const { return entries_.begin(); }
  auto end() const { return entries_.end(); }

 private:
  std::map<std::string, Entry> entries_;
};

/// "a, b, c" — for messages that list the valid ids.
inline std::string joinIds(const std::vector<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids) {
    if (!out.empty()) out += ", ";
    out += id;
  }
  return out;
}

}  // namespace fclass
