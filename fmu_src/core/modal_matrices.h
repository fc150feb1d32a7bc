// M q'' + C q' + K q = F of MODEL.md section 4 from the L2e-only terms, the
// point terms at the mass and the motion of the drives.
#pragma once

#include "modal_basis.h"
#include "modal_types.h"
#include "parameters.h"

namespace tb {

struct Motion {
    double v_B = 0.0, a_B = 0.0;  // extension velocity and acceleration
    double v = 0.0, a = 0.0;      // ground velocity and acceleration of the mass
};

struct ModalSystem {
    Mat M, C, K;
    Vec F;
};

struct LoadCase {
    double m_P = 0.0, g = 0.0, zeta = 0.0;
    Formulation formulation = Formulation::consistent;
};

void assemble_system(const LengthTerms& t, const PointTerms& p, const Motion& mo, const LoadCase& lc,
                     ModalSystem& out);

}  // namespace tb
