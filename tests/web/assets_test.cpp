#include "web/assets.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace manifold::web {
namespace {

std::string ReadSource(const std::string& name) {
  std::ifstream in(std::string(MANIFOLD_SOURCE_DIR) + "/src/web/page/" + name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Assets, ThePageIsEmbeddedByteForByte) {
  for (const char* name : {"index.html", "app.js", "app.css", "favicon.svg"}) {
    const Asset* asset = FindAsset(std::string("/") + name);
    ASSERT_NE(asset, nullptr) << name;
    EXPECT_EQ(asset->body, ReadSource(name)) << name;
  }
  ASSERT_NE(FindAsset("/"), nullptr);
  EXPECT_EQ(FindAsset("/")->path, "/index.html");
  EXPECT_EQ(FindAsset("/")->content_type, "text/html; charset=utf-8");
  EXPECT_EQ(FindAsset("/app.js")->content_type, "text/javascript; charset=utf-8");
}

TEST(Assets, NothingElseIsServed) {
  for (const char* path : {"", "/index.htm", "/../CMakeLists.txt", "/%2e%2e/etc/passwd", "//app.js",
                           "/app.js/", "/APP.JS", "/etc/passwd", "index.html"}) {
    EXPECT_EQ(FindAsset(path), nullptr) << path;
  }
}

TEST(Assets, ThePageLoadsNothingFromElsewhere) {
  for (const char* name : {"index.html", "app.js", "app.css"}) {
    const std::string body(FindAsset(std::string("/") + name)->body);
    EXPECT_EQ(body.find("http://"), std::string::npos) << name;
    EXPECT_EQ(body.find("https://"), std::string::npos) << name;
    EXPECT_EQ(body.find("//cdn"), std::string::npos) << name;
    EXPECT_EQ(body.find("@import"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace manifold::web
