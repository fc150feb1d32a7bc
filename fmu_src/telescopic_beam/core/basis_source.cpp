#include "hidden_symbols.h"
#include "basis_source.h"

#include "table_cache.h"

namespace tb TB_HIDDEN {

BasisSource::BasisSource(const BeamSegments& b, double L2, int n_modes, bool tabulate, double L2e_min,
                         double L2e_max, Formulation formulation)
    : b_(b), L2_(L2), n_(n_modes), formulation_(formulation) {
    // The process's table for this geometry: built here only if no other instance holds it.
    if (tabulate) table_ = shared_length_table(TableKey{b, L2, n_modes, L2e_min, L2e_max, formulation});
}

void BasisSource::update(double L2e) {
    if (valid_ && L2e == basis_.L2e) return;
    if (table_) {
        table_->evaluate(L2e, basis_, terms_);
    } else {
        basis_ = basis_at_length(b_, L2e, n_);
        terms_ = length_terms(b_, L2_, basis_);
    }
    valid_ = true;
    step_valid_ = false;  // the direct path's step terms point into terms_
}

const StepTerms& BasisSource::step_terms(double L2e, unsigned parts) {
    if (step_valid_ && L2e == step_L2e_ && (step_.parts & parts) == parts) return step_;
    if (table_) {
        // At the same L2e it adds the parts missing (the outputs' tip after a step).
        if (!step_valid_ || L2e != step_L2e_) step_.parts = 0;
        table_->evaluate_step(L2e, parts, step_);
    } else {
        update(L2e);
        step_terms_of(basis_, terms_, formulation_, step_);
    }
    step_L2e_ = L2e;
    step_valid_ = true;
    return step_;
}

const LoadTerms& BasisSource::loads(double L2e) {
    if (!loads_valid_ || L2e != loads_L2e_) {
        if (table_) {
            table_->evaluate_loads(L2e, loads_);
        } else {
            update(L2e);
            loads_ = load_terms(b_, L2_, basis_);
        }
        loads_valid_ = true;
        loads_L2e_ = L2e;
    }
    return loads_;
}

const BasisAtLength& BasisSource::basis(double L2e) {
    update(L2e);
    return basis_;
}

const LengthTerms& BasisSource::terms(double L2e) {
    update(L2e);
    return terms_;
}

}  // namespace tb
