// Text placed in SVG or HTML markup.
#pragma once

#include <string>

namespace asip {

/// `s` with &, <, > and " replaced by their entities, fit for XML / HTML text and for
/// attribute values in double quotes.
std::string EscapeMarkup(const std::string& s);

}  // namespace asip
