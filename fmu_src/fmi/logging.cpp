#include "hidden_symbols.h"
#include "logging.h"

#include <cstring>
#include <utility>

namespace tb_fmi TB_HIDDEN {

namespace {

constexpr unsigned bit(LogCategory c) { return 1u << static_cast<unsigned>(c); }
constexpr unsigned kAll = (1u << kNumCategories) - 1u;

// Errors and warnings are reported even when the master did not ask for debug
// logging: a rejected call must say why. loggingOn adds the debug categories.
// The master can still switch any of them off with fmi2SetDebugLogging.
unsigned initial_mask(bool logging_on) {
    return logging_on ? kAll : (bit(LogCategory::status_error) | bit(LogCategory::status_warning));
}

}  // namespace

Logger::Logger(LogSink sink, std::string instance_name, bool logging_on)
    : sink_(sink),
      instance_name_(std::move(instance_name)),
      mask_(initial_mask(logging_on)),
      initial_mask_(mask_) {}

void Logger::log(Status status, LogCategory c, const std::string& message) const {
    if (!enabled(c) || sink_.emit == nullptr || sink_.callback == nullptr) return;
    sink_.emit(sink_, instance_name_, status, category_name(c), message.c_str());
}

bool Logger::set_categories(bool on, const std::vector<std::string>& names, std::string& unknown) {
    unsigned selected = 0;
    if (names.empty()) selected = kAll;
    for (const std::string& name : names) {
        unsigned i = 0;
        while (i < kNumCategories && name != kCategoryNames[i]) ++i;
        if (i == kNumCategories) {
            unknown = name;
            return false;
        }
        selected |= 1u << i;
    }
    mask_ = on ? (mask_ | selected) : (mask_ & ~selected);
    return true;
}

const char* category_name(LogCategory c) { return kCategoryNames[static_cast<unsigned>(c)]; }

std::string category_list() {
    std::string out;
    for (unsigned i = 0; i < kNumCategories; ++i) out += (i ? ", " : "") + std::string(kCategoryNames[i]);
    return out;
}

}  // namespace tb_fmi
