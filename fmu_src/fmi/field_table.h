// A model's parameters (or inputs) as one field table: the model lists each
// field once, with its value reference, in a struct with
//
//   template <class S, class F> static void visit(S& s, F&& f);  // f(vr, s.field) for each field
//
// in the order of the saved state, and set, get, save, load and compare follow
// from that list here. A field is a double (Real), an int or an enum (Integer,
// its value the enum's) or a bool (Boolean). Loading checks each value as the
// setters do: finite, and within the range the model description gives its
// variable (the generated table), so a state holds only values a master could
// have set.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "hidden_symbols.h"
#include "byte_stream.h"
#include "variable_table.h"

namespace tb_fmi TB_HIDDEN {

namespace field_table_detail TB_HIDDEN {

template <class Field>
constexpr VarType type_of() {
    if constexpr (std::is_same_v<Field, bool>) return VarType::boolean;
    else if constexpr (std::is_same_v<Field, double>) return VarType::real;
    else {
        static_assert(std::is_same_v<Field, int> || std::is_enum_v<Field>,
                      "a field is a double, an int, an enum or a bool");
        return VarType::integer;
    }
}

// The value a master sets or gets for a field of that type.
template <VarType type> struct ValueOf;
template <> struct ValueOf<VarType::real> { using type = double; };
template <> struct ValueOf<VarType::integer> { using type = int; };
template <> struct ValueOf<VarType::boolean> { using type = bool; };

inline std::string shown(double x) {
    // Integer ranges are exact in a double.
    return x == std::floor(x) && std::abs(x) < 1e15 ? std::to_string(static_cast<long long>(x)) : std::to_string(x);
}

// Why x is not a value the setters admit for vr, or "".
inline std::string value_problem(ValueRef vr, double x) {
    const VariableInfo* v = find_any_variable(vr);
    const std::string name = v != nullptr ? v->name : "value reference " + std::to_string(vr);
    if (!std::isfinite(x)) return name + " is not finite";
    if (v != nullptr && ((v->has_min && x < v->min) || (v->has_max && x > v->max)))
        return name + " = " + shown(x) + " is out of range [" + (v->has_min ? shown(v->min) : "-inf") + ", " +
               (v->has_max ? shown(v->max) : "inf") + "]";
    return "";
}

}  // namespace field_table_detail

// Calls act(field) on the field of vr whose variable takes a Value (double,
// int or bool); false when no such field has vr.
template <class Table, class Value, class Struct, class Act>
bool with_field(Struct& s, ValueRef vr, Act&& act) {
    bool found = false;
    Table::visit(s, [&](ValueRef r, auto& field) {
        using Field = std::decay_t<decltype(field)>;
        constexpr VarType type = field_table_detail::type_of<Field>();
        if constexpr (std::is_same_v<typename field_table_detail::ValueOf<type>::type, Value>) {
            if (r == vr && !found) {
                act(field);
                found = true;
            }
        }
    });
    return found;
}

// Sets the field of vr to value; false when no field of value's type has vr.
template <class Table, class Struct, class Value>
bool set_field(Struct& s, ValueRef vr, Value value) {
    return with_field<Table, Value>(s, vr, [&](auto& field) {
        field = static_cast<std::decay_t<decltype(field)>>(value);
    });
}

// Reads the field of vr into value; false when no field of value's type has vr.
template <class Table, class Struct, class Value>
bool get_field(const Struct& s, ValueRef vr, Value& value) {
    return with_field<Table, Value>(s, vr, [&](const auto& field) { value = static_cast<Value>(field); });
}

// Whether vr is a field of the table (of any type).
template <class Table, class Struct>
bool has_field(const Struct& s, ValueRef vr) {
    bool found = false;
    Table::visit(s, [&](ValueRef r, const auto&) { found = found || r == vr; });
    return found;
}

// Every field, bit for bit.
template <class Table, class Struct>
bool same_fields(const Struct& a, const Struct& b) {
    // Pairs up the fields of a and b by value reference (each is listed once).
    bool same = true;
    Table::visit(a, [&](ValueRef vr, const auto& x) {
        using Field = std::decay_t<decltype(x)>;
        using Value = typename field_table_detail::ValueOf<field_table_detail::type_of<Field>()>::type;
        Value y{};
        same = same && get_field<Table>(b, vr, y) && static_cast<Value>(x) == y;
    });
    return same;
}

// The fields in the table's order: a double as f64, an int or an enum as i32, a bool as one byte.
template <class Table, class Struct>
void write_fields(ByteWriter& w, const Struct& s) {
    Table::visit(s, [&](ValueRef, const auto& field) {
        using Field = std::decay_t<decltype(field)>;
        constexpr VarType type = field_table_detail::type_of<Field>();
        if constexpr (type == VarType::real) w.f64(field);
        else if constexpr (type == VarType::integer) w.i32(static_cast<std::int32_t>(field));
        else w.boolean(field);
    });
}

// The fields as write_fields wrote them; the first value the setters would
// refuse fails r with a message naming it.
template <class Table, class Struct>
void read_fields(ByteReader& r, Struct& s) {
    Table::visit(s, [&](ValueRef vr, auto& field) {
        using Field = std::decay_t<decltype(field)>;
        constexpr VarType type = field_table_detail::type_of<Field>();
        double x = 0.0;
        if constexpr (type == VarType::real) x = field = r.f64();
        else if constexpr (type == VarType::integer) {
            const std::int32_t i = r.i32();
            x = i;
            field = static_cast<Field>(i);
        } else {
            field = r.boolean();
            return;
        }
        if (!r.ok()) return;
        const std::string problem = field_table_detail::value_problem(vr, x);
        if (!problem.empty()) r.fail(problem);
    });
}

}  // namespace tb_fmi
