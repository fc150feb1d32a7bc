// Log categories of modelDescription.xml and the one place that calls the
// master's logger. A message is formatted only when its category is enabled,
// so a disabled category costs a bit test and nothing else (no allocation in
// fmi2DoStep / fmi3DoStep). Knows neither standard's types: the wrapper of
// each standard supplies the LogSink that calls its master's callback.
#pragma once

#include <string>
#include <vector>
#include "hidden_symbols.h"

namespace tb_fmi TB_HIDDEN {

// A call's outcome, numbered as fmi2Status and fmi3Status both number it
// (each wrapper checks that at compile time and casts).
enum class Status : int { ok = 0, warning = 1, discard = 2, error = 3 };

// How a message reaches the master: FMI 2.0 and 3.0 loggers differ in
// signature, so emit() knows the master's function and how to call it.
struct LogSink {
    using Emit = void (*)(const LogSink& sink, const std::string& instance_name, Status status,
                          const char* category, const char* message);
    using AnyFunction = void (*)();
    Emit emit = nullptr;
    AnyFunction callback = nullptr;  // the master's logger, cast back to its type by emit
    void* environment = nullptr;     // the master's pointer handed back with every message
};

// The order of <LogCategories> in modelDescription.xml (checked at compile
// time against the generated table in logging.cpp).
enum class LogCategory : unsigned { status_error = 0, status_warning = 1, events = 2, all = 3 };
constexpr unsigned kNumCategories = 4;
// Their names, which each model's <LogCategories> lists in this order (checked by model_identity.cpp).
inline constexpr const char* kCategoryNames[kNumCategories] = {"logStatusError", "logStatusWarning", "logEvents",
                                                               "logAll"};

class Logger {
public:
    Logger(LogSink sink, std::string instance_name, bool logging_on);

    bool enabled(LogCategory c) const { return (mask_ & (1u << static_cast<unsigned>(c))) != 0; }
    void log(Status status, LogCategory c, const std::string& message) const;

    // fmi2SetDebugLogging / fmi3SetDebugLogging: n == 0 switches every category; otherwise only the
    // named ones. False (and nothing changes) when a name is not declared;
    // unknown is then that name.
    bool set_categories(bool on, const std::vector<std::string>& names, std::string& unknown);
    // Back to what the instantiation's loggingOn gave (fmi2Reset, fmi3Reset).
    void restore_initial() { mask_ = initial_mask_; }

    const std::string& instance_name() const { return instance_name_; }

private:
    LogSink sink_;
    std::string instance_name_;
    unsigned mask_;
    unsigned initial_mask_;
};

const char* category_name(LogCategory c);
// "logStatusError, logStatusWarning, logEvents, logAll"
std::string category_list();

}  // namespace tb_fmi
