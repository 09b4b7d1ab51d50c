// mesh_cache.h: a renderer's models on the GPU, by model_cache_key, the most recently drawn
// kept. Each tessellation is a mesh of its own: a drag of the tessellation, or a zoom of the
// world view through its levels of detail, makes one per level, and the teapot at 64 is 266k
// triangles (tens of megabytes with its GPU copy). A cache that kept them all would grow for
// as long as a lecture lasts; this one keeps the kCapacity drawn last, and a model dropped is
// loaded again the next time it is drawn (the same mesh: the same pixels).
//
// Pure bookkeeping: the renderer owns the GL objects in its entries and frees them in the
// `drop` it passes (with its context current, as when it made them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace gt {

template <class Entry>
class MeshCache {
  public:
    // The screen view's model, the world view's (another tessellation when small there), and
    // a few of those before, for going back and forth.
    static constexpr std::size_t kCapacity = 6;

    // The entry for `key`, marked as drawn now; nullptr when it is not held.
    Entry* find(const std::string& key) {
        const auto it = entries_.find(key);
        if (it == entries_.end()) return nullptr;
        it->second.used = ++clock_;
        return &it->second.entry;
    }
    // Holds `e` for `key` (not held yet), first dropping the entry drawn longest ago when full.
    // An entry returned earlier stays valid until kCapacity other keys have been added since
    // it was last found or added.
    template <class Drop>
    Entry& add(const std::string& key, Entry e, Drop drop) {
        if (entries_.size() >= kCapacity) {
            auto oldest = entries_.begin();
            for (auto it = entries_.begin(); it != entries_.end(); ++it)
                if (it->second.used < oldest->second.used) oldest = it;
            drop(oldest->second.entry);
            entries_.erase(oldest);
        }
        Slot& s = entries_.emplace(key, Slot{std::move(e), ++clock_}).first->second;
        return s.entry;
    }
    template <class Drop>
    void clear(Drop drop) {
        for (auto& [key, s] : entries_) drop(s.entry);
        entries_.clear();
    }
    std::size_t size() const { return entries_.size(); }
    bool holds(const std::string& key) const { return entries_.count(key) > 0; }

  private:
    struct Slot {
        Entry entry;
        std::uint64_t used = 0;
    };
    std::map<std::string, Slot> entries_;
    std::uint64_t clock_ = 0;
};

}  // namespace gt
