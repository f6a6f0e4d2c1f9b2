// README's key table is the key table: every binding appears there as its own row,
// "| keys | does |", and the table has no key row the bindings lack.
#include "viewer/key_bindings.h"

#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>
#include <string>

namespace vkphong::viewer {
namespace {

std::string readme() {
    std::ifstream in(VKPHONG_README);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The rows of the table whose header is "| key | does |".
std::vector<std::string> keyRows(const std::string& text) {
    std::vector<std::string> rows;
    const std::size_t start = text.find("| key | does |");
    if (start == std::string::npos) return rows;
    std::istringstream lines(text.substr(start));
    std::string line;
    std::getline(lines, line);  // header
    std::getline(lines, line);  // |---|---|
    while (std::getline(lines, line) && line.starts_with("|")) rows.push_back(line);
    return rows;
}

std::string rowOf(const KeyBinding& b) { return "| " + std::string(b.keys) + " | " + std::string(b.does) + " |"; }

TEST(KeyTable, readmeListsEveryBindingAsItsOwnRow) {
    const std::vector<std::string> rows = keyRows(readme());
    ASSERT_FALSE(rows.empty()) << "README has no \"| key | does |\" table";
    std::set<std::string> expected;
    for (const KeyBinding& b : keyBindings()) expected.insert(rowOf(b));
    const std::set<std::string> found(rows.begin(), rows.end());
    for (const std::string& row : expected) EXPECT_TRUE(found.count(row)) << "README lacks: " << row;
    for (const std::string& row : found) EXPECT_TRUE(expected.count(row)) << "README has a row no binding has: " << row;
}

TEST(KeyTable, everyActionHasExactlyOneRowAndNoChordIsBoundTwice) {
    std::set<int> actions;
    std::set<std::pair<int, bool>> chords;
    for (const KeyBinding& b : keyBindings()) {
        EXPECT_TRUE(actions.insert(int(b.action)).second) << b.keys;
        for (const Chord& c : b.chords) EXPECT_TRUE(chords.insert({c.key, c.shift}).second) << b.keys;
        EXPECT_NE(bindingFor(b.chords.front().key, b.chords.front().shift), nullptr);
        EXPECT_EQ(bindingFor(b.chords.front().key, b.chords.front().shift)->action, b.action) << b.keys;
    }
    EXPECT_EQ(actions.size(), std::size_t(Action::Quit) + 1) << "an action without a key";
}

}  // namespace
}  // namespace vkphong::viewer
