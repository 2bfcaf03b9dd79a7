// The self-contained replay page: the embedded template with its CSS, three.js (and licence), the
// page's script and the replay data inlined, so the one HTML file opens from file:// offline.
//   std::string html = replayPage(replayDataJson(plan, &trace, title), title);
//   core::writeFileAtomically("replay.html", html);
#pragma once

#include <string>

namespace trussmorph::viewer {

// `dataJson` as replayDataJson returns it (no '<' in it); `title` is escaped for HTML.
std::string replayPage(const std::string& dataJson, const std::string& title);

}  // namespace trussmorph::viewer
