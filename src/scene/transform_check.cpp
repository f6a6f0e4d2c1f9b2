#include "transform_check.h"

#include "traverse.h"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace vkphong::scene {
namespace {

double determinant3(const glm::mat4& m) { return glm::determinant(glm::dmat3(glm::mat3(m))); }

// "0", or the shortest text that reads back as the float.
std::string determinantText(double det) {
    if (det == 0.0) return "0";  // not "-0"
    std::array<char, 32> text{};
    const auto end = std::to_chars(text.data(), text.data() + text.size(), static_cast<float>(det)).ptr;
    return std::string(text.data(), end);
}

// The operation's key in the file: readOp accepts exactly these.
const char* keyOf(TransformOp::Kind kind) {
    switch (kind) {
    case TransformOp::Kind::Translate: return "translate";
    case TransformOp::Kind::Rotate: return "rotate";
    case TransformOp::Kind::Scale: return "scale";
    case TransformOp::Kind::Matrix: return "matrix";
    }
    return "";
}

// An operation to blame: its JSON path and its own determinant.
struct Culprit {
    JsonPath path;
    double determinant = 0.0;
};

// The first operation of `t` (at `path`, the transform list) that is singular by itself.
std::optional<Culprit> firstSingular(const Transform& t, const JsonPath& path, std::span<const float> parameters) {
    for (std::size_t i = 0; i < t.size(); ++i) {
        MatrixStack alone;
        apply(Transform{t[i]}, parameters, alone);
        if (isSingular(alone.top())) return Culprit{path.index(i).key(keyOf(t[i].kind)), determinant3(alone.top())};
    }
    return std::nullopt;
}

// Walks the tree as traverse() does, keeping one stack, and collects the messages.
class Check {
public:
    Check(const Scene& scene, std::span<const float> parameters)
        : file_(scene.file.string()), parameters_(parameters) {}

    std::vector<std::string> run(const Node& root) {
        visit(root, false);
        return std::move(warnings_);
    }

private:
    // True if some geometry at or below `node` is drawn flat. `blamed`: an edge above
    // is singular and has been (or will be) named for it.
    bool visit(const Node& node, bool blamed) {
        const std::size_t at = warnings_.size();
        const std::optional<Culprit> edge = firstSingular(node.transform, node.path.key("transform"), parameters_);
        stack_.push();
        apply(node.transform, parameters_, stack_);
        bool flat = false;
        for (std::size_t i = 0; i < node.geometry.size(); ++i) {
            flat = drawsFlat(node.geometry[i], node.path.key("geometry").index(i), blamed || edge) || flat;
        }
        for (const Node& child : node.children) flat = visit(child, blamed || edge) || flat;
        stack_.pop();
        if (flat && edge) {  // before the messages from below it: file order
            warnings_.insert(warnings_.begin() + std::ptrdiff_t(at), message(*edge, "geometry below is flat"));
        }
        return flat;
    }

    bool drawsFlat(const Geometry& g, const JsonPath& path, bool blamed) {
        stack_.push();
        apply(g.transform, parameters_, stack_);
        const glm::mat4 model = stack_.top();
        stack_.pop();
        if (!isSingular(model)) return false;
        if (auto own = firstSingular(g.transform, path.key("transform"), parameters_)) {
            warnings_.push_back(message(*own, "this geometry is flat"));
        } else if (!blamed) {
            warnings_.push_back(file_ + ": " + path.text() + ": singular model matrix (determinant " +
                                determinantText(determinant3(model)) + "): this geometry is flat");
        }
        return true;
    }

    std::string message(const Culprit& c, const std::string& consequence) const {
        return file_ + ": " + c.path.text() + ": singular transform (determinant " + determinantText(c.determinant) +
               "): " + consequence;
    }

    std::string file_;
    std::span<const float> parameters_;
    MatrixStack stack_;
    std::vector<std::string> warnings_;
};

}  // namespace

bool isSingular(const glm::mat4& m) {
    const glm::dmat3 d(glm::mat3{m});
    const double bound = glm::length(d[0]) * glm::length(d[1]) * glm::length(d[2]);
    return std::isfinite(bound) && !(std::abs(glm::determinant(d)) > kSingularRatio * bound);
}

std::vector<std::string> singularTransformWarnings(const Scene& scene, std::span<const float> parameters) {
    try {
        return Check(scene, parameters).run(scene.root);
    } catch (const std::invalid_argument&) {
        return {};
    }
}

}  // namespace vkphong::scene
