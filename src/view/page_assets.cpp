#include "view/page_assets.hpp"

namespace crater {

std::optional<PageAsset> pageAsset(std::string_view name) {
  if (name.find('/') != std::string_view::npos) return std::nullopt;
  const std::string_view text = embeddedPageFile(name);
  if (text.empty()) return std::nullopt;
  std::string_view type = "text/plain; charset=utf-8";
  if (name.ends_with(".html")) type = "text/html; charset=utf-8";
  if (name.ends_with(".js")) type = "text/javascript; charset=utf-8";
  if (name.ends_with(".css")) type = "text/css; charset=utf-8";
  return PageAsset{text, type};
}

}  // namespace crater
