// Text from a file made safe to print on a terminal, on one line: no byte of it can
// move the cursor, change colours, ring the bell or start a new line that looks like
// vkphong's own output.
#pragma once

#include <string>
#include <string_view>

namespace vkphong::app {

// `text` with valid UTF-8 kept and everything else escaped: \n, \r and \t as such,
// other control characters (C0, DEL, and C1 as U+0080..U+009F) and bytes that are not
// valid UTF-8 as \xNN, one per byte. A backslash stays one, so a shell command in a
// value can still be pasted (the escapes are for reading, not for reversing).
std::string escapedForTerminal(std::string_view text);

}  // namespace vkphong::app
