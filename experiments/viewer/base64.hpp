// Base64 (RFC 4648, with padding) of a byte string, for binary arrays inside the replay page's JSON.
//   std::string text = base64("abc");   // "YWJj"
#pragma once

#include <string>
#include <string_view>

namespace trussmorph::viewer {

std::string base64(std::string_view bytes);

}  // namespace trussmorph::viewer
