// The page (src/view/page/: index.html, viewer.js, viewer.css), embedded in the binary at
// build time by cmake/view.cmake, so `crater view` needs no files beside it.
#pragma once

#include <optional>
#include <string_view>

namespace crater {

struct PageAsset {
  std::string_view text;
  std::string_view content_type;
};

/// The embedded file of that name ("index.html", "viewer.js", "viewer.css"); nullopt for
/// any other name (so no request path ever reaches the file system).
std::optional<PageAsset> pageAsset(std::string_view name);

/// The generated table (crater_embedded_page.cpp): the text, empty for an unknown name.
std::string_view embeddedPageFile(std::string_view name);

}  // namespace crater
