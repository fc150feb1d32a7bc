#include "basis_source.h"

namespace tb {

BasisSource::BasisSource(const BeamSegments& b, double L2, int n_modes) : b_(b), L2_(L2), n_(n_modes) {}

void BasisSource::update(double L2e) {
    if (valid_ && L2e == basis_.L2e) return;
    basis_ = basis_by_differences(b_, L2e, n_);
    terms_ = length_terms(b_, L2_, basis_);
    valid_ = true;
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
