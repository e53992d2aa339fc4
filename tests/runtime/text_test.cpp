#include <doctest/doctest.h>

#include "runtime/base/hash.h"
#include "runtime/base/text.h"

using namespace mgr;

TEST_CASE("runtime/text: edit distance counts a transposition as one edit")
{
    CHECK(editDistance("width", "width") == 0);
    CHECK(editDistance("widht", "width") == 1);
    CHECK(editDistance("image.volum", "image.volume") == 1);
    CHECK(editDistance("abc", "xyz") == 3);
}

TEST_CASE("runtime/text: did-you-mean suggests only close names")
{
    const std::vector<std::string> names{"image.volume", "image.labels", "image.segment"};
    CHECK(didYouMean("image.volum", names) == " (did you mean 'image.volume'?)");
    CHECK(didYouMean("compositor.raycast", names).empty());
}

TEST_CASE("runtime/hash: equal input gives equal hashes, and field boundaries matter")
{
    CHECK(Hasher().add("abc").value() == Hasher().add("abc").value());
    CHECK(Hasher().add("ab").add("c").value() != Hasher().add("a").add("bc").value());
    CHECK(hashHex(0x1234).size() == 16);
}
