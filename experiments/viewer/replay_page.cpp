#include "experiments/viewer/replay_page.hpp"

#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "experiments/viewer/page_assets.hpp"

namespace trussmorph::viewer {

namespace {

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string replayPage(const std::string& dataJson, const std::string& title) {
  const PageAssets assets = pageAssets();
  const std::vector<std::pair<std::string_view, std::string_view>> parts = {
      {"@TITLE@", title},  // replaced by its escaped form below
      {"@CSS@", assets.css},
      {"@THREE_LICENCE@", assets.threeLicence},
      {"@THREE@", assets.three},
      {"@ORBIT_CONTROLS@", assets.orbitControls},
      {"@DATA@", dataJson},
      {"@SCRIPT@", assets.script},
  };
  const std::string escapedTitle = escapeHtml(title);
  std::string page;
  page.reserve(assets.html.size() + assets.three.size() + dataJson.size() + assets.script.size() + (1 << 16));
  std::string_view rest = assets.html;
  for (const auto& [placeholder, content] : parts) {
    const std::size_t at = rest.find(placeholder);
    if (at == std::string_view::npos) {
      throw std::logic_error("page.html lacks the placeholder " + std::string(placeholder));
    }
    page.append(rest.substr(0, at));
    page.append(placeholder == "@TITLE@" ? std::string_view(escapedTitle) : content);
    rest.remove_prefix(at + placeholder.size());
  }
  page.append(rest);
  return page;
}

}  // namespace trussmorph::viewer
