#include "hidden_symbols.h"
#include "model_identity.h"

#include "logging.h"
#include "value_refs.h"

namespace tb_fmi TB_HIDDEN {

namespace {

constexpr bool same_text(const char* a, const char* b) {
    return *a == *b && (*a == '\0' || same_text(a + 1, b + 1));
}

constexpr bool categories_match_xml() {
    if (kNumLogCategories != static_cast<int>(kNumCategories)) return false;
    for (unsigned i = 0; i < kNumCategories; ++i)
        if (!same_text(kCategoryNames[i], kLogCategoryNames[i])) return false;
    return true;
}
static_assert(categories_match_xml(),
              "LogCategory must list the <LogCategories> of modelDescription.xml, in the same order");

constexpr ModelIdentity kIdentity{kModelIdentifier, kGuid, kVariables, kNumVariables};

}  // namespace

const ModelIdentity& model_identity() { return kIdentity; }

}  // namespace tb_fmi
