// The page, its script and its style sheet, embedded in the binary at build time from
// src/web/page/ (embed_assets.cmake): the operator's laptop may be offline, and no file is ever
// read on a request. The project's own HTML/JS/CSS; no CDN, no third-party code.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace manifold::web {

struct Asset {
  std::string_view path;          // "/index.html", "/app.js", ...
  std::string_view content_type;  // with charset
  std::string_view body;
};

// Every embedded asset (generated table).
std::span<const Asset> EmbeddedAssets();

// The asset served at a request path (without query): "/" is "/index.html"; nullptr otherwise.
// Only exact matches against the table: "..", "%2e" and friends simply match nothing.
const Asset* FindAsset(std::string_view path);

}  // namespace manifold::web
