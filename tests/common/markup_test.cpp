// Text in SVG and HTML markup: the four characters that would end or open markup become
// entities, everything else (UTF-8 included) stays as it is.
#include "common/markup.h"

#include <gtest/gtest.h>

namespace asip {
namespace {

TEST(Markup, EscapesAmpersandBracketsAndDoubleQuotes) {
  EXPECT_EQ(EscapeMarkup(R"(a < b && c > "d")"), "a &lt; b &amp;&amp; c &gt; &quot;d&quot;");
  EXPECT_EQ(EscapeMarkup("it's 2.5 m\xc2\xb2"), "it's 2.5 m\xc2\xb2");
  EXPECT_EQ(EscapeMarkup(""), "");
  EXPECT_EQ(EscapeMarkup("&amp;"), "&amp;amp;");  // escaped once more, never decoded
}

}  // namespace
}  // namespace asip
