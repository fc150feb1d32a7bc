#include "hidden_symbols.h"
#include "variable_table.h"

#include "model_identity.h"

namespace tb_fmi TB_HIDDEN {

const VariableInfo* find_variable(VarType type, ValueRef vr) {
    const VariableInfo* v = find_any_variable(vr);
    return (v != nullptr && v->type == type) ? v : nullptr;
}

const VariableInfo* find_any_variable(ValueRef vr) {
    // Value references are unique over all types (the generator checks it).
    for (const VariableInfo& v : model_identity())
        if (v.vr == vr) return &v;
    return nullptr;
}

const char* type_name(VarType t) {
    switch (t) {
        case VarType::real: return "Real";
        case VarType::integer: return "Integer";
        case VarType::boolean: return "Boolean";
        case VarType::string: return "String";
        case VarType::uint64: return "UInt64";
    }
    return "?";
}

const char* causality_name(Causality c) {
    switch (c) {
        case Causality::parameter: return "parameter";
        case Causality::calculatedParameter: return "calculatedParameter";
        case Causality::structuralParameter: return "structuralParameter";
        case Causality::input: return "input";
        case Causality::output: return "output";
        case Causality::local: return "local";
        case Causality::independent: return "independent";
    }
    return "?";
}

const char* variability_name(Variability v) {
    switch (v) {
        case Variability::constant: return "constant";
        case Variability::fixed: return "fixed";
        case Variability::tunable: return "tunable";
        case Variability::discrete: return "discrete";
        case Variability::continuous: return "continuous";
    }
    return "?";
}

}  // namespace tb_fmi
