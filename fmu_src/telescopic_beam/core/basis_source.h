// Where the model gets the L2e-dependent basis from: evaluated directly at
// each new L2e (cached for the last one), or interpolated from a table built
// once per geometry and process and shared by the instances (parameter
// `tabulate`, for speed; table_cache.h).
#pragma once

#include <memory>

#include "hidden_symbols.h"
#include "length_table.h"
#include "modal_basis.h"
#include "step_terms.h"

namespace tb TB_HIDDEN {

class BasisSource {
public:
    BasisSource(const BeamSegments& b, double L2, int n_modes, bool tabulate, double L2e_min, double L2e_max,
                Formulation formulation = Formulation::consistent);

    // What a step needs at L2e (step_terms.h), with at least the parts asked
    // for filled (segment_part of the mass's segment, kTipPart, ...); valid
    // until the next call with another L2e or other parts.
    const StepTerms& step_terms(double L2e, unsigned parts);
    // Basis and L2e-only terms at L2e; valid until the next call with another L2e.
    const BasisAtLength& basis(double L2e);
    const LengthTerms& terms(double L2e);
    // The load integrals at L2e (docs/model.md#base-coupling), for the outputs only;
    // valid until the next call with another L2e.
    const LoadTerms& loads(double L2e);

private:
    void update(double L2e);
    BeamSegments b_;
    double L2_;
    int n_;
    Formulation formulation_;
    bool valid_ = false;
    std::shared_ptr<const LengthTable> table_;  // immutable once built, shared by the instances of its geometry
    BasisAtLength basis_;
    LengthTerms terms_;
    bool step_valid_ = false;
    double step_L2e_ = 0.0;  // asked for (step_.L2e is where the table was read: clamped to its range)
    StepTerms step_;
    bool loads_valid_ = false;
    double loads_L2e_ = 0.0;
    LoadTerms loads_;
};

}  // namespace tb
