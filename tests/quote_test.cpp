// quote() and oneLine(): what a message shows of a string from a file or a library.
#include "quote.hpp"

#include <gtest/gtest.h>

#include <string>

#include "error.hpp"

namespace lightlab {
namespace {

using namespace std::string_literals;

bool hasControl(const std::string& s) {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) return true;
  }
  return false;
}

TEST(Quote, PlainTextIsOnlyQuoted) {
  EXPECT_EQ(quote("2.0"), "\"2.0\"");
  EXPECT_EQ(quote(""), "\"\"");
  EXPECT_EQ(quote("KHR_materials_unlit"), "\"KHR_materials_unlit\"");
}

TEST(Quote, ControlCharactersQuotesAndBackslashesAreEscaped) {
  EXPECT_EQ(quote("a\nb"), "\"a\\nb\"");
  EXPECT_EQ(quote("\r\t"), "\"\\r\\t\"");
  EXPECT_EQ(quote("\x1b[31mred"), "\"\\x1b[31mred\"");
  // A NUL in the middle must not end the text: the rest of the message follows it.
  EXPECT_EQ(quote("a\0b"s), "\"a\\x00b\"");
  EXPECT_EQ(quote("\x7f"), "\"\\x7f\"");
  EXPECT_EQ(quote("say \"hi\" \\o/"), "\"say \\\"hi\\\" \\\\o/\"");
}

TEST(Quote, Utf8IsKeptButBrokenBytesAndC1ControlsAreEscaped) {
  EXPECT_EQ(quote("h\xc3\xa9llo \xe2\x82\xac"), "\"h\xc3\xa9llo \xe2\x82\xac\"");  // héllo €
  EXPECT_EQ(quote("\xff"), "\"\\xff\"");
  EXPECT_EQ(quote("\xc3"), "\"\\xc3\"");  // a lead byte without its continuation
  EXPECT_EQ(quote("\xc2\x9b"
                  "2J"),
            "\"\\xc2\\x9b2J\"");                            // U+009B is CSI to some terminals
  EXPECT_EQ(quote("\xed\xa0\x80"), "\"\\xed\\xa0\\x80\"");  // a UTF-16 surrogate
  EXPECT_EQ(quote("\xc0\xaf"), "\"\\xc0\\xaf\"");           // an overlong '/'
}

TEST(Quote, LongValuesAreCutAndSayTheirSize) {
  const std::string huge(20u << 20, 'A');
  const std::string q = quote(huge);
  EXPECT_EQ(q, "\"" + std::string(kMaxQuotedBytes, 'A') + "...\" (20971520 bytes)");
  EXPECT_EQ(quote(std::string(kMaxQuotedBytes, 'b')), "\"" + std::string(kMaxQuotedBytes, 'b') + "\"");
}

TEST(Quote, ACutNeverSplitsACharacterOrAnEscape) {
  std::string accents;
  for (int i = 0; i < 100; ++i) accents += "\xc3\xa9";
  const std::string q = quote(accents, 9);  // room for 4 whole characters, not 4.5
  EXPECT_EQ(q, "\"\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9...\" (200 bytes)");
  EXPECT_EQ(quote(std::string(20, '\n'), 7), "\"\\n\\n\\n...\" (20 bytes)");
}

TEST(OneLine, JoinsLinesAndKeepsShortCleanTextAsItIs) {
  EXPECT_EQ(oneLine("File not found : a.bin\nFile not found : b.bin\n"),
            "File not found : a.bin / File not found : b.bin");
  EXPECT_EQ(oneLine("one line"), "one line");
  EXPECT_EQ(oneLine("a\r\n\r\nb  \n"), "a / b");
  EXPECT_EQ(oneLine("bell\a and \x1b]0;title\a"), "bell\\x07 and \\x1b]0;title\\x07");
  EXPECT_EQ(oneLine("keeps \"quotes\" and \\"), "keeps \"quotes\" and \\");
}

TEST(OneLine, ALongTextKeepsBothEnds) {
  const std::string path = "/" + std::string(5000, 'd') + "/model.gltf";
  const std::string line = oneLine(path);
  EXPECT_LE(line.size(), kMaxLineBytes);
  EXPECT_EQ(line.rfind("/dd", 0), 0u) << line;
  EXPECT_NE(line.find(" ... "), std::string::npos) << line;
  EXPECT_EQ(line.substr(line.size() - 11), "/model.gltf") << line;
}

TEST(Printable, EscapesLineBreaksInANameAndCutsItsMiddle) {
  EXPECT_EQ(printable("evil\nname.gltf"), "evil\\nname.gltf");
  EXPECT_EQ(printable("models/ok.gltf"), "models/ok.gltf");
  const std::string shown = printable(std::string(600, 'n') + "\x1b.glb");
  EXPECT_LE(shown.size(), kMaxLineBytes);
  EXPECT_EQ(shown.substr(shown.size() - 8), "\\x1b.glb");
}

TEST(OneLine, IsIdempotent) {
  for (const std::string& s : {"a\nb"s, "\x1b[2J"s, "x\0y"s, std::string(1000, 'z') + "\n"}) {
    const std::string once = oneLine(s);
    EXPECT_EQ(oneLine(once), once);
    EXPECT_FALSE(hasControl(once)) << once;
  }
}

TEST(ErrorMessage, IsOneBoundedLineWhateverItsParts) {
  const Error e("evil\nname\x1b[31m.gltf", "unsupported glTF version " + quote("2\n\0x"s) + " (only 2.x)");
  const std::string what = e.what();
  EXPECT_EQ(what, "evil\\nname\\x1b[31m.gltf: unsupported glTF version \"2\\n\\x00x\" (only 2.x)");
  const Error big(std::string(3000, 's'), std::string(30u << 20, 'r'));
  EXPECT_LE(std::string(big.what()).size(), 2 * kMaxLineBytes + 2);
  EXPECT_EQ(std::string(Error("", "plain").what()), "plain");
}

}  // namespace
}  // namespace lightlab
