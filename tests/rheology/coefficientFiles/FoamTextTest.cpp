// repeatedEntry (src/rheology/coefficientFiles/FoamText.hpp): the first key
// given twice at the top level of a dictionary text, against texts written
// here with their line numbers counted by hand.
#include <gtest/gtest.h>

#include <string>

#include "coefficientFiles/FoamText.hpp"

using namespace suspension;

TEST(FoamText, RepeatedEntryNamesTheKeyAndBothLines) {
  const std::string text =
      "// fitted\n"          // 1
      "alphaQS     0.5;\n"   // 2
      "/* a block\n"         // 3
      "   comment */\n"      // 4
      "phiC 0.58;\n"         // 5
      "alphaQS 0.6; // again\n";  // 6
  const RepeatedEntry r = repeatedEntry(text);
  EXPECT_EQ(r.key, "alphaQS");
  EXPECT_EQ(r.firstLine, 2);
  EXPECT_EQ(r.secondLine, 6);
}

TEST(FoamText, KeysOfSubDictionariesValuesAndDirectivesAreNotRepeats) {
  // the same key in two sub-dictionaries, a value that spells a key, two
  // #include lines, and a key in a comment: none repeats at the top level
  const std::string text =
      "#include \"a\"\n"
      "#include \"b\"\n"
      "one { phiC 0.5; }\n"
      "two { phiC 0.6; }\n"
      "law phiC;\n"
      "// phiC 0.7;\n"
      "phiC 0.58;\n";
  EXPECT_EQ(repeatedEntry(text).key, "");
  // ... but the sub-dictionary's name given twice is
  const RepeatedEntry r = repeatedEntry("one { a 1; }\n\none { a 2; }\n");
  EXPECT_EQ(r.key, "one");
  EXPECT_EQ(r.firstLine, 1);
  EXPECT_EQ(r.secondLine, 3);
}
