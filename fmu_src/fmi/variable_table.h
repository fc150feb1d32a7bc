// The shape of the variable table that fmu_src/gen_value_refs.py generates
// from each model description (build/<model>/generated/value_refs.h). The wrapper checks
// every get/set against it; it knows names and kinds, never the physics.
#pragma once
#include "hidden_symbols.h"

namespace tb_fmi TB_HIDDEN {

using ValueRef = unsigned int;  // fmi2ValueReference, fmi3ValueReference

// real, integer: FMI 2.0 Real, Integer = FMI 3.0 Float64, Int32; uint64 only in FMI 3.0.
enum class VarType { real, integer, boolean, string, uint64 };
enum class Causality { parameter, calculatedParameter, structuralParameter, input, output, local, independent };
enum class Variability { constant, fixed, tunable, discrete, continuous };

struct VariableInfo {
    const char* name;
    ValueRef vr;
    VarType type;
    Causality causality;
    Variability variability;
    const char* unit;
    double start_real;
    int start_integer;
    bool start_boolean;
    bool has_start;
    double min, max;  // the XML's min/max (Integer ranges are exact in a double)
    bool has_min, has_max;
    ValueRef dimension;        // FMI 3.0 array: the structural parameter holding its length
    bool has_dimension;
    bool intermediate_update;  // FMI 3.0: accessible in intermediate update mode (intermediateUpdate = true)
};

// The variable of that type with that value reference, or nullptr.
const VariableInfo* find_variable(VarType type, ValueRef vr);
// Any variable with that value reference (to say what a wrong-type access hit).
const VariableInfo* find_any_variable(ValueRef vr);

const char* type_name(VarType t);
const char* causality_name(Causality c);
const char* variability_name(Variability v);

}  // namespace tb_fmi
