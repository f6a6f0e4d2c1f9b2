// A matrix operation's 16 values, kept out of line: a TransformOp is mostly a translate,
// rotate or scale, and 16 values inline made every op 324 bytes (a 100,000-node scene's
// transforms alone were 32 MB of page faults). Reads like the std::array<Value, 16> it
// replaces: an op that holds none reads 16 default Values; writing allocates them.
#pragma once

#include <array>
#include <cstddef>
#include <memory>

namespace vkphong::scene {

template <typename V>
class MatrixValues {
public:
    using Values = std::array<V, 16>;

    MatrixValues() = default;
    MatrixValues(const MatrixValues& other) : values_(other.values_ ? std::make_unique<Values>(*other.values_) : nullptr) {}
    MatrixValues(MatrixValues&&) noexcept = default;
    MatrixValues& operator=(const MatrixValues& other) {
        if (this != &other) values_ = other.values_ ? std::make_unique<Values>(*other.values_) : nullptr;
        return *this;
    }
    MatrixValues& operator=(MatrixValues&&) noexcept = default;

    static constexpr std::size_t size() { return 16; }
    // Whether the values are held (written at least once): an op that is not a matrix holds none.
    bool held() const { return values_ != nullptr; }

    // All 16, column-major; the default ones when none are held.
    const Values& values() const { return values_ ? *values_ : kDefault; }
    Values& values() {
        if (!values_) values_ = std::make_unique<Values>();
        return *values_;
    }

    const V& operator[](std::size_t i) const { return values()[i]; }
    V& operator[](std::size_t i) { return values()[i]; }
    auto begin() const { return values().begin(); }
    auto end() const { return values().end(); }
    auto begin() { return values().begin(); }
    auto end() { return values().end(); }

private:
    static inline const Values kDefault{};
    std::unique_ptr<Values> values_;
};

}  // namespace vkphong::scene
