#include <catch2/catch.hpp>

#include <string>

#include "experiments/viewer/base64.hpp"

using trussmorph::viewer::base64;

TEST_CASE("base64 gives the RFC 4648 test vectors") {
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foob") == "Zm9vYg==");
  CHECK(base64("fooba") == "Zm9vYmE=");
  CHECK(base64("foobar") == "Zm9vYmFy");
}

TEST_CASE("base64 encodes every byte value, high bit set included") {
  CHECK(base64(std::string("\xff\xfe\x00\x80", 4)) == "//4AgA==");
  CHECK(base64(std::string("\x00\x00\x00", 3)) == "AAAA");
}
