#include "import/quoted.h"

namespace vkphong::import {

std::string inQuotes(std::string_view s) {
    std::string out(1, '"');  // not "\"" + s + "\"": GCC 12 warns falsely (-Wrestrict) on that
    out.append(s.substr(0, kMaxQuoted)).push_back('"');
    if (s.size() > kMaxQuoted) out.append("...");
    return out;
}

}  // namespace vkphong::import
