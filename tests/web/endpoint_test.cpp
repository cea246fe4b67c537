#include "web/endpoint.h"

#include <gtest/gtest.h>

namespace manifold::web {
namespace {

TEST(Endpoint, ParsesPortsAndHosts) {
  auto port = ParseEndpoint("9000");
  ASSERT_TRUE(port.ok());
  EXPECT_EQ(port->host, "127.0.0.1");
  EXPECT_EQ(port->port, 9000);
  auto any = ParseEndpoint("0.0.0.0:8080");
  ASSERT_TRUE(any.ok());
  EXPECT_EQ(any->host, "0.0.0.0");
  EXPECT_EQ(any->port, 8080);
  auto v6 = ParseEndpoint("[::1]:0");
  ASSERT_TRUE(v6.ok());
  EXPECT_EQ(v6->host, "::1");
  EXPECT_EQ(v6->port, 0);
  EXPECT_EQ(ToString(*v6), "[::1]:0");
  EXPECT_EQ(ToString(*any), "0.0.0.0:8080");
  for (const char* bad :
       {"", "x", "65536", "-1", ":80", "host:", "::1:80", "[::1]", "[]:80", "80 ", "host:8o"}) {
    EXPECT_FALSE(ParseEndpoint(bad).ok()) << "accepted: " << bad;
  }
}

}  // namespace
}  // namespace manifold::web
