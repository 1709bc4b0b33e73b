#pragma once
// The name `Json` without the library's definitions, for headers that only declare functions taking or
// returning it: nlohmann's json is a heavy header, and most files that include such a header never
// touch a Json. Files that build or read one include sandbox/core/json.h.
#include <nlohmann/json_fwd.hpp>

namespace rasp {

using Json = nlohmann::ordered_json;

}  // namespace rasp
