#include "scenefile/transform_check.h"

#include "import/quoted.h"
#include "scene/traverse.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace vkphong::scenefile {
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
const char* keyOf(scene::TransformOp::Kind kind) {
    switch (kind) {
    case scene::TransformOp::Kind::Translate: return "translate";
    case scene::TransformOp::Kind::Rotate: return "rotate";
    case scene::TransformOp::Kind::Scale: return "scale";
    case scene::TransformOp::Kind::Matrix: return "matrix";
    case scene::TransformOp::Kind::Quaternion: return "rotation";  // only an import makes these
    }
    return "";
}

// An operation to blame: its index in its transform list and its own determinant.
struct Culprit {
    std::size_t op = 0;
    double determinant = 0.0;
};

// Walks the tree as traverse() does, keeping one stack, and collects the messages.
class Check {
public:
    Check(const scene::Scene& scene, const NodePaths& paths, std::span<const float> parameters)
        : scene_(scene), paths_(paths), file_(scene.file.string()), parameters_(parameters), boxes_(scene.meshes.size()) {}

    std::vector<std::string> run(const scene::Node& root) {
        visit(root, false);
        return std::move(warnings_);
    }

private:
    // True if some geometry at or below `node` is drawn flat. `blamed`: an edge above
    // is singular and has been (or will be) named for it.
    // Paths are made for messages only: most nodes have none.
    bool visit(const scene::Node& node, bool blamed) {
        const std::size_t at = warnings_.size();
        const std::optional<Culprit> edge = firstSingular(node.transform);
        stack_.push();
        scene::apply(node.transform, parameters_, stack_);
        bool flat = false, overflows = false;
        for (std::size_t i = 0; i < node.geometry.size(); ++i) {
            flat = drawsFlat(node.geometry[i], i, blamed || edge) || flat;
            overflows = overflows || overflowsFloat(node.geometry[i]);
        }
        if (overflows) {
            std::string where = file_ + ": " + paths_.of(at_).text();
            if (!node.name.empty()) where.append(" ").append(import::inQuotes(node.name));  // not " " + ...: GCC 12 warns falsely
            warnings_.push_back(where + ": its transform moves its geometry past the float range, or so far from the origin that "
                                "float positions cannot resolve it: it cannot be drawn");
        }
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            at_.push_back(i);
            flat = visit(node.children[i], blamed || edge) || flat;
            at_.pop_back();
        }
        stack_.pop();
        if (flat && edge) {  // before the messages from below it: file order
            warnings_.insert(warnings_.begin() + std::ptrdiff_t(at),
                             message(paths_.of(at_).key("transform"), node.transform, *edge, "geometry below is flat"));
        }
        return flat;
    }

    // The first operation of `t` that is singular by itself.
    std::optional<Culprit> firstSingular(const scene::Transform& t) {
        for (std::size_t i = 0; i < t.size(); ++i) {
            alone_.loadIdentity();
            one_.front() = t[i];
            scene::apply(one_, parameters_, alone_);
            if (isSingular(alone_.top())) return Culprit{i, determinant3(alone_.top())};
        }
        return std::nullopt;
    }

    // Geometry `index` of the node being visited.
    bool drawsFlat(const scene::Geometry& g, std::size_t index, bool blamed) {
        stack_.push();
        scene::apply(g.transform, parameters_, stack_);
        const glm::mat4 model = stack_.top();
        stack_.pop();
        if (!isSingular(model)) return false;
        const import::JsonPath path = paths_.of(at_).key("geometry").index(index);
        if (auto own = firstSingular(g.transform)) {
            warnings_.push_back(message(path.key("transform"), g.transform, *own, "this geometry is flat"));
        } else if (!blamed) {
            warnings_.push_back(file_ + ": " + path.text() + ": singular model matrix (determinant " +
                                determinantText(determinant3(model)) + "): this geometry is flat");
        }
        return true;
    }

    // Whether a corner of the mesh's box leaves the float range under the model matrix
    // (the box's corners bound every vertex, in double as the transform is affine).
    bool overflowsFloat(const scene::Geometry& g) {
        stack_.push();
        scene::apply(g.transform, parameters_, stack_);
        const glm::dmat4 model = stack_.top();
        stack_.pop();
        const Box& box = boxOf(g.mesh);
        if (!box.any) return false;
        glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 p(corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
                               corner & 4 ? box.hi.z : box.lo.z);
            const glm::dvec3 q(model * glm::dvec4(p, 1.0));
            const double most = std::numeric_limits<float>::max();
            if (!(std::abs(q.x) <= most && std::abs(q.y) <= most && std::abs(q.z) <= most)) return true;
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
        // So far from the origin that a float's spacing there (2^-23 of it) is more than the
        // geometry's size: it collapses to a point (a model moved by 1e38 draws nothing).
        const glm::dvec3 reach = glm::max(glm::abs(lo), glm::abs(hi));
        const double far = std::max({reach.x, reach.y, reach.z});
        const double size = glm::length(hi - lo);
        return size > 0.0 && far * std::ldexp(1.0, -23) > size;
    }

    struct Box {
        bool made = false, any = false;
        glm::dvec3 lo{0.0}, hi{0.0};
    };

    const Box& boxOf(std::uint32_t mesh) {
        Box& box = boxes_.at(mesh);
        if (box.made) return box;
        box.made = true;
        for (const scene::Vertex& v : scene_.meshes[mesh].vertices) {
            const glm::dvec3 p(v.position);
            box.lo = box.any ? glm::min(box.lo, p) : p;
            box.hi = box.any ? glm::max(box.hi, p) : p;
            box.any = true;
        }
        return box;
    }

    // `list` is the path of the transform list `t` that holds the culprit.
    std::string message(const import::JsonPath& list, const scene::Transform& t, const Culprit& c,
                        const std::string& consequence) const {
        return file_ + ": " + list.index(c.op).key(keyOf(t[c.op].kind)).text() + ": singular transform (determinant " +
               determinantText(c.determinant) + "): " + consequence;
    }

    const scene::Scene& scene_;
    const NodePaths& paths_;
    TreePath at_;  // the node being visited
    std::string file_;
    std::span<const float> parameters_;
    std::vector<Box> boxes_;  // by mesh, made when first drawn
    scene::MatrixStack stack_;
    scene::MatrixStack alone_;               // firstSingular's, for one operation
    scene::Transform one_ = scene::Transform(1);  // and the operation
    std::vector<std::string> warnings_;
};

}  // namespace

bool isSingular(const glm::mat4& m) {
    const glm::dmat3 d(glm::mat3{m});
    const double bound = glm::length(d[0]) * glm::length(d[1]) * glm::length(d[2]);
    return std::isfinite(bound) && !(std::abs(glm::determinant(d)) > kSingularRatio * bound);
}

std::vector<std::string> singularTransformWarnings(const scene::Scene& scene, const NodePaths& paths,
                                                   std::span<const float> parameters) {
    try {
        return Check(scene, paths, parameters).run(scene.root);
    } catch (const std::invalid_argument&) {
        return {};
    }
}

}  // namespace vkphong::scenefile
