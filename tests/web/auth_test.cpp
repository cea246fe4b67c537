#include "web/auth.h"

#include <gtest/gtest.h>

#include <set>

namespace manifold::web {
namespace {

TEST(Auth, TokensAreLongHexAndDiffer) {
  std::set<std::string> seen;
  for (int i = 0; i < 50; ++i) {
    const std::string t = GenerateToken();
    ASSERT_EQ(t.size(), 32u);
    EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos) << t;
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 50u);
}

TEST(Auth, TokenMatchesOnlyTheExactToken) {
  EXPECT_TRUE(TokenMatches("abc123", "abc123"));
  EXPECT_FALSE(TokenMatches("abc124", "abc123"));
  EXPECT_FALSE(TokenMatches("abc12", "abc123"));
  EXPECT_FALSE(TokenMatches("abc1234", "abc123"));
  EXPECT_FALSE(TokenMatches("", "abc123"));
  EXPECT_FALSE(TokenMatches("", ""));  // no token configured: nothing matches
}

TEST(Auth, LoopbackHosts) {
  for (const char* host :
       {"127.0.0.1", "127.1.2.3", "::1", "0:0:0:0:0:0:0:1", "localhost", "::ffff:127.0.0.1"}) {
    EXPECT_TRUE(IsLoopbackHost(host)) << host;
  }
  for (const char* host : {"0.0.0.0", "::", "192.168.1.10", "10.0.0.1", "128.0.0.1", "example.org",
                           "localhost.evil.com", "", "::ffff:10.0.0.1"}) {
    EXPECT_FALSE(IsLoopbackHost(host)) << host;
  }
  EXPECT_TRUE(AnonymousViewingAllowed("127.0.0.1"));
  EXPECT_FALSE(AnonymousViewingAllowed("0.0.0.0"));
}

TEST(Auth, HostHeaders) {
  EXPECT_EQ(HostOfAuthority("127.0.0.1:8080").value_or("?"), "127.0.0.1");
  EXPECT_EQ(HostOfAuthority("[::1]:8080").value_or("?"), "::1");
  EXPECT_EQ(HostOfAuthority("localhost").value_or("?"), "localhost");
  EXPECT_FALSE(HostOfAuthority("").has_value());
  EXPECT_FALSE(HostOfAuthority("[::1").has_value());
  EXPECT_FALSE(HostOfAuthority("host:80x").has_value());
  EXPECT_FALSE(HostOfAuthority("::1:80").has_value());
  EXPECT_TRUE(LoopbackHostHeaderAllowed("127.0.0.1:8080"));
  EXPECT_TRUE(LoopbackHostHeaderAllowed("localhost:8081"));
  EXPECT_TRUE(LoopbackHostHeaderAllowed("[::1]:8080"));
  // DNS rebinding: another site's name resolved to 127.0.0.1.
  EXPECT_FALSE(LoopbackHostHeaderAllowed("attacker.example:8080"));
  EXPECT_FALSE(LoopbackHostHeaderAllowed(""));
}

TEST(Auth, OriginMustBeThePagesOwn) {
  EXPECT_TRUE(OriginAllowed("", "127.0.0.1:8080"));  // not a browser
  EXPECT_TRUE(OriginAllowed("http://127.0.0.1:8080", "127.0.0.1:8080"));
  EXPECT_FALSE(OriginAllowed("http://evil.example", "127.0.0.1:8080"));
  EXPECT_FALSE(OriginAllowed("http://127.0.0.1:8081", "127.0.0.1:8080"));
  EXPECT_FALSE(OriginAllowed("null", "127.0.0.1:8080"));
}

TEST(Auth, QueryParameters) {
  EXPECT_EQ(QueryParameter("/ws?token=abc", "token").value_or("?"), "abc");
  EXPECT_EQ(QueryParameter("/ws?x=1&token=a%2Fb+c", "token").value_or("?"), "a/b c");
  EXPECT_EQ(QueryParameter("/ws?token=", "token").value_or("?"), "");
  EXPECT_EQ(QueryParameter("/ws?token", "token").value_or("?"), "");
  EXPECT_FALSE(QueryParameter("/ws", "token").has_value());
  EXPECT_FALSE(QueryParameter("/ws?tok=1", "token").has_value());
  EXPECT_FALSE(QueryParameter("/ws?token=%zz", "token").has_value());
  EXPECT_FALSE(QueryParameter("/ws?token=%2", "token").has_value());
  EXPECT_EQ(TargetPath("/ws?token=abc"), "/ws");
  EXPECT_EQ(TargetPath("/app.js"), "/app.js");
}

}  // namespace
}  // namespace manifold::web
