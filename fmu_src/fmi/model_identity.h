// What the shared wrapper knows of the one model it is linked with, read from
// that model's description: its identifier, its GUID (FMI 3.0: instantiation
// token) and its variable table. model_identity.cpp, compiled with the
// model's generated value_refs.h, is the one wrapper source compiled once per
// model; every other wrapper source is compiled once per standard and shared
// by all models (cmake/tb_add_fmu.cmake).
#pragma once
#include "hidden_symbols.h"
#include "variable_table.h"

namespace tb_fmi TB_HIDDEN {

struct ModelIdentity {
    const char* identifier;
    const char* guid;
    const VariableInfo* variables;
    int n_variables;

    const VariableInfo* begin() const { return variables; }
    const VariableInfo* end() const { return variables + n_variables; }
};

const ModelIdentity& model_identity();

}  // namespace tb_fmi
