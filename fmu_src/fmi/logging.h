// Log categories of modelDescription.xml and the one place that calls the
// master's logger. A message is formatted only when its category is enabled,
// so a disabled category costs a bit test and nothing else (no allocation in
// fmi2DoStep).
#pragma once

#include <string>
#include <vector>

#include "fmi2Functions.h"

namespace tb_fmi {

// The order of <LogCategories> in modelDescription.xml (checked at compile
// time against the generated table in logging.cpp).
enum class LogCategory : unsigned { status_error = 0, status_warning = 1, events = 2, all = 3 };
constexpr unsigned kNumCategories = 4;

class Logger {
public:
    Logger(fmi2CallbackLogger callback, fmi2ComponentEnvironment environment, std::string instance_name,
           bool logging_on);

    bool enabled(LogCategory c) const { return (mask_ & (1u << static_cast<unsigned>(c))) != 0; }
    void log(fmi2Status status, LogCategory c, const std::string& message) const;

    // fmi2SetDebugLogging: n == 0 switches every category; otherwise only the
    // named ones. False (and nothing changes) when a name is not declared;
    // unknown is then that name.
    bool set_categories(bool on, const std::vector<std::string>& names, std::string& unknown);
    // Back to what fmi2Instantiate's loggingOn gave (fmi2Reset).
    void restore_initial() { mask_ = initial_mask_; }

    const std::string& instance_name() const { return instance_name_; }

private:
    fmi2CallbackLogger callback_;
    fmi2ComponentEnvironment environment_;
    std::string instance_name_;
    unsigned mask_;
    unsigned initial_mask_;
};

const char* category_name(LogCategory c);
// "logStatusError, logStatusWarning, logEvents, logAll"
std::string category_list();

}  // namespace tb_fmi
