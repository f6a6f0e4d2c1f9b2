#include "member_comment.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <utility>

namespace vkphong::glsl {
namespace {

// The comment's words; "1, 0.5, 0" is one word "1,0.5,0", as an author might space it.
std::vector<std::string> commentWords(std::string_view line) {
    const std::size_t start = line.find("//");
    if (start == std::string_view::npos) return {};
    std::string text(line.substr(start + 2));
    for (std::size_t comma = text.find(','); comma != std::string::npos; comma = text.find(',', comma + 1)) {
        while (comma > 0 && std::isspace(static_cast<unsigned char>(text[comma - 1]))) text.erase(--comma, 1);
        while (comma + 1 < text.size() && std::isspace(static_cast<unsigned char>(text[comma + 1])))
            text.erase(comma + 1, 1);
    }
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string word; in >> word;) words.push_back(word);
    return words;
}

// A C float ("0.5", "-2", "1e-3", "+.5"), finite, and a whole number for an int member.
std::optional<float> number(std::string_view word, UserType type) {
    if (word.starts_with('+')) word.remove_prefix(1);
    float value = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) return std::nullopt;
    if (type == UserType::Int && value != std::floor(value)) return std::nullopt;
    return value;
}

std::string quoted(std::string_view word) {
    return std::string("'").append(word).append("'");  // GCC 12 warns falsely on "'" + ...
}

class Reader {
public:
    Reader(std::vector<std::string> words, UserType type) : words_(std::move(words)), type_(type) {}

    MemberComment read() {
        while (at_ < words_.size() && out_.error.empty()) {
            const std::string& word = words_[at_++];
            if (word == "range" && !out_.range) readRange();
            else if (word == "default" && out_.defaultValue.empty()) readDefault();
            else if (word == "range" || word == "default") out_.error = quoted(word) + " appears twice";
            else out_.error = "expected 'range' or 'default' in the comment, found " + quoted(word);
        }
        if (out_.error.empty()) checkRange();
        return out_;
    }

private:
    std::string next(std::string_view what) {
        if (at_ < words_.size()) return words_[at_++];
        out_.error = "expected " + std::string(what) + ", found the end of the comment";
        return {};
    }

    std::string numberKind() const {
        return type_ == UserType::Int ? "an integer (the member is an int)" : "a number";
    }

    void readRange() {
        float bounds[2] = {0, 0};
        for (float& bound : bounds) {
            const std::string word = next(numberKind() + " after 'range' (range MIN MAX)");
            if (!out_.error.empty()) return;
            const std::optional<float> value = number(word, type_);
            if (!value) {
                out_.error = "expected " + numberKind() + " after 'range' (range MIN MAX), found " + quoted(word);
                return;
            }
            bound = *value;
        }
        out_.range = UserRange{bounds[0], bounds[1]};
    }

    void readDefault() {
        const uint32_t count = componentCount(type_);
        const std::string word = next(numberKind() + " after 'default'");
        if (!out_.error.empty()) return;
        std::vector<float> values;
        for (std::size_t start = 0;;) {
            const std::size_t comma = std::min(word.find(',', start), word.size());
            const std::optional<float> value = number(std::string_view(word).substr(start, comma - start), type_);
            if (!value) {
                out_.error = "expected " + numberKind() + " after 'default', found " + quoted(word);
                return;
            }
            values.push_back(*value);
            if (comma == word.size()) break;
            start = comma + 1;
        }
        if (values.size() == 1) values.assign(count, values.front());
        if (values.size() != count) {
            out_.error = "default " + word + " has " + std::to_string(values.size()) + " numbers, a " +
                         std::string(glslName(type_)) + " takes " + (count == 1 ? "1" : "1 or " + std::to_string(count));
            return;
        }
        out_.defaultValue = values;
        defaultWord_ = word;
    }

    void checkRange() {
        if (!out_.range) return;
        const UserRange r = *out_.range;
        std::ostringstream range;
        range << r.min << " " << r.max;
        if (r.min > r.max) {
            out_.error = "range " + range.str() + ": MIN is greater than MAX";
            return;
        }
        const bool inside = std::all_of(out_.defaultValue.begin(), out_.defaultValue.end(),
                                        [&](float v) { return v >= r.min && v <= r.max; });
        if (!inside) out_.error = "default " + defaultWord_ + " is outside the range " + range.str();
    }

    std::vector<std::string> words_;
    UserType type_;
    std::size_t at_ = 0;
    std::string defaultWord_;
    MemberComment out_;
};

}  // namespace

MemberComment parseMemberComment(std::string_view line, UserType type) {
    std::vector<std::string> words = commentWords(line);
    if (words.empty() || (words.front() != "range" && words.front() != "default")) return {};  // a note
    return Reader(std::move(words), type).read();
}

}  // namespace vkphong::glsl
