// Whole-file output that is either complete or absent: written to a temporary name, then renamed.
// Onto a symbolic link, its target is replaced (the link stays); a device or FIFO is written through.
//   writeFileAtomically("plan.json", text);   // throws OutputError when it cannot
#pragma once

#include <string>

namespace trussmorph::core {

void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace trussmorph::core
