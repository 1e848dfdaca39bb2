// Values echoed in messages: control bytes and bytes that are not UTF-8 escaped, long values cut
// at 80 characters with "…", everything else as it was.
#include "core/message_text.h"

#include <gtest/gtest.h>

using namespace shadelab;

TEST(MessageText, ControlBytesAreEscaped) {
    EXPECT_EQ(escape_controls("a\x1b[31mred\a"), "a\\x1b[31mred\\x07");
    EXPECT_EQ(escape_controls(std::string("nul\0here", 8)), "nul\\x00here");
    EXPECT_EQ(escape_controls("one\ntwo\r\tthree\x7f"), "one\\ntwo\\r\\tthree\\x7f");
    EXPECT_EQ(escape_controls("\xc2\x9b"
                              "2J"),
              "\\u009b2J")
        << "C1 controls (CSI) too";
}

TEST(MessageText, BytesThatAreNotUtf8AreEscapedAndUtf8IsKept) {
    EXPECT_EQ(escape_controls("n·h ≈ α′ 🙂"), "n·h ≈ α′ 🙂");
    EXPECT_EQ(escape_controls("\xff\xfe"), "\\xff\\xfe");
    EXPECT_EQ(escape_controls("\xe2\x82"), "\\xe2\\x82") << "a sequence cut short";
    EXPECT_EQ(escape_controls("\xc0\xaf"), "\\xc0\\xaf") << "an overlong '/'";
    EXPECT_EQ(escape_controls("\xed\xa0\x80"), "\\xed\\xa0\\x80") << "a surrogate";
}

TEST(MessageText, EscapingTwiceChangesNothing) {
    const std::string once = escape_controls("\x1b\xff\n\\x41 ok");
    EXPECT_EQ(escape_controls(once), once);
}

TEST(MessageText, LongValuesAreCutAtEightyCharacters) {
    EXPECT_EQ(shown(std::string(80, 'x')), std::string(80, 'x'));
    EXPECT_EQ(shown(std::string(1 << 20, 'x')), std::string(80, 'x') + "…");
    std::string greek;
    for (int i = 0; i < 100; ++i) greek += "α";
    std::string eighty;
    for (int i = 0; i < 80; ++i) eighty += "α";
    EXPECT_EQ(shown(greek), eighty + "…") << "characters, not bytes";
    EXPECT_EQ(shown(std::string(100, '\x1b')).substr(0, 8), "\\x1b\\x1b");
    EXPECT_EQ(in_quotes("mesh"), "'mesh'");
}
