// One L2e table per geometry per process (docs/performance.md#one-table-per-geometry):
// instances whose table inputs are equal share one read-only LengthTable,
// across instances and threads. The table is built once, by the first
// instance that asks for it; instances asking for it meanwhile, in other
// threads, wait for that build instead of starting their own.
//
// Memory: a table lives while an instance uses it. When the last one lets go
// it is freed at once, unless a TableKeeper exists (the FMU adapter holds one
// per FMU instance, so that a run after fmi2Reset, which builds the model
// again, finds its table): then the most recently used tables are kept, least
// recently used dropped first, up to kKeptTableBytes in all, and every kept
// table is freed when the last keeper goes.
#pragma once

#include <cstddef>
#include <memory>

#include "hidden_symbols.h"
#include "length_table.h"

namespace tb TB_HIDDEN {

// Everything a LengthTable is built from: equal keys give equal tables. The
// table depends on nothing else (not on m_P, g, dt, zeta, the initial state:
// its panels and grids are judged on a fixed load case; the formulation
// decides how its step rows combine the matrices, step_terms.h). A new
// input of the table, such as the geometry of more stages, must join this
// key; table_cache.cpp refuses to compile until its comparison covers it.
struct TableKey {
    BeamSegments segments;
    double L2 = 0.0;
    int n_modes = 0;
    double L2e_min = 0.0, L2e_max = 0.0;
    Formulation formulation = Formulation::consistent;
};

// The process's table for these inputs, built now if no instance holds it
// (or it is not kept). Thread-safe. Throws what the table's build throws.
std::shared_ptr<const LengthTable> shared_length_table(const TableKey& key);

// While one exists, tables no instance uses are kept (bounded, above).
class TableKeeper {
public:
    TableKeeper();
    ~TableKeeper();
    TableKeeper(const TableKeeper&) = delete;
    TableKeeper& operator=(const TableKeeper&) = delete;
};

constexpr std::size_t kKeptTableBytes = 64u << 20;

struct TableCacheStats {
    std::size_t builds = 0;      // tables built by this process so far
    std::size_t alive = 0;       // tables that exist now (used or kept)
    std::size_t kept = 0;        // tables held by the keepers
    std::size_t kept_bytes = 0;  // their memory
};
TableCacheStats table_cache_stats();

}  // namespace tb
