// The command line's name for each request field: what the libraries' messages say
// ("eye 1,2: ...") the user reads with the option ("--eye 1,2: ...").
#pragma once

#include "capture/field_text.h"

#include <string>

namespace vkphong::app {

std::string optionName(capture::Field field);

// From now on, every capture message names options, not fields (capture::showFieldsAs).
void nameOptionsInMessages();

}  // namespace vkphong::app
