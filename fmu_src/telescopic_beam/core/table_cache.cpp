#include "hidden_symbols.h"
#include "table_cache.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <vector>

namespace tb TB_HIDDEN {
namespace {

// The key as the bits of its fields: tables are shared only between inputs
// that are equal to the last bit (no tolerance, so a shared table is the very
// table the instance would have built for itself).
constexpr std::size_t kKeyFields = 19;
using KeyBits = std::array<std::uint64_t, kKeyFields>;

// A field added to BeamSegments or TableKey changes these sizes: add it to
// key_bits, then update the sizes. BeamSegments: five doubles, the stage
// count (padded to a double) and four arrays of two (stages 3 and 4).
static_assert(sizeof(BeamSegments) == 14 * sizeof(double), "BeamSegments changed: make key_bits cover it");
static_assert(sizeof(TableKey) == sizeof(BeamSegments) + 5 * sizeof(double), "TableKey changed: make key_bits cover it");

std::uint64_t bits(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

std::uint64_t bits(int i) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(i)); }

KeyBits key_bits(const TableKey& k) {
    const BeamSegments& s = k.segments;
    return {bits(s.L1), bits(s.rhoA1), bits(s.EI1), bits(s.rhoA2), bits(s.EI2), bits(s.stages),
            bits(s.offset[0]), bits(s.offset[1]), bits(s.rhoA_more[0]), bits(s.rhoA_more[1]),
            bits(s.EI_more[0]), bits(s.EI_more[1]), bits(s.L_more[0]), bits(s.L_more[1]), bits(k.L2),
            bits(k.n_modes), bits(k.L2e_min), bits(k.L2e_max), static_cast<std::uint64_t>(k.formulation)};
}

// One key's table. `build` is held while the table is built, so a second
// instance of the same key waits for it; other keys build meanwhile. `table`
// is read and written under the registry's mutex.
struct Slot {
    std::mutex build;
    std::weak_ptr<const LengthTable> table;
};

using Table = std::shared_ptr<const LengthTable>;

struct Registry {
    std::mutex mutex;  // guards everything below and each slot's table (never held while a table is built)
    std::map<KeyBits, std::shared_ptr<Slot>> slots;
    std::size_t keepers = 0;
    std::deque<Table> kept;  // most recently used first
    std::size_t builds = 0;

    // Drops the slots of freed tables that no thread is building.
    void prune() {
        for (auto it = slots.begin(); it != slots.end();)
            it = (it->second.use_count() == 1 && it->second->table.expired()) ? slots.erase(it) : std::next(it);
    }

    // With a keeper: t to the front of the kept tables, the least recently
    // used beyond kKeptTableBytes out (into `dropped`, freed by the caller
    // outside the lock).
    void keep(const Table& t, std::vector<Table>& dropped) {
        if (keepers == 0) return;
        const auto at = std::find(kept.begin(), kept.end(), t);
        if (at != kept.end()) kept.erase(at);
        kept.push_front(t);
        std::size_t bytes = 0;
        for (std::size_t i = 0; i < kept.size(); ++i) {
            bytes += kept[i]->bytes();
            if (bytes > kKeptTableBytes) {
                dropped.insert(dropped.end(), kept.begin() + static_cast<std::ptrdiff_t>(i), kept.end());
                kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(i), kept.end());
                break;
            }
        }
    }
};

Registry& registry() {
    static Registry r;  // constructed on first use (thread-safe), lives until the library is unloaded
    return r;
}

}  // namespace

std::shared_ptr<const LengthTable> shared_length_table(const TableKey& key) {
    Registry& r = registry();
    std::shared_ptr<Slot> slot;
    {
        const std::lock_guard<std::mutex> lock(r.mutex);
        r.prune();
        std::shared_ptr<Slot>& s = r.slots[key_bits(key)];
        if (!s) s = std::make_shared<Slot>();
        slot = s;
    }
    std::vector<Table> dropped;  // freed after the locks are released
    const std::lock_guard<std::mutex> building(slot->build);
    Table table;
    {
        const std::lock_guard<std::mutex> lock(r.mutex);
        table = slot->table.lock();
        if (table) r.keep(table, dropped);
    }
    if (!table) {
        table = std::make_shared<const LengthTable>(key.segments, key.L2, key.n_modes, key.L2e_min, key.L2e_max,
                                                    key.formulation);
        const std::lock_guard<std::mutex> lock(r.mutex);
        slot->table = table;
        ++r.builds;
        r.keep(table, dropped);
    }
    return table;
}

TableKeeper::TableKeeper() {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    ++r.keepers;
}

TableKeeper::~TableKeeper() {
    Registry& r = registry();
    std::deque<Table> dropped;  // freed after the lock is released
    const std::lock_guard<std::mutex> lock(r.mutex);
    if (--r.keepers == 0) dropped.swap(r.kept);
}

TableCacheStats table_cache_stats() {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    TableCacheStats s;
    s.builds = r.builds;
    for (const auto& kv : r.slots)
        if (!kv.second->table.expired()) ++s.alive;
    s.kept = r.kept.size();
    for (const Table& t : r.kept) s.kept_bytes += t->bytes();
    return s;
}

}  // namespace tb
