#include "scene/traversal_trace.h"

#include <algorithm>
#include <utility>

namespace vkphong::scene {
namespace {

TraceOp resolved(const TransformOp& op, std::span<const float> parameters) {
    TraceOp out{op.kind, {}};
    const auto add = [&](const Value& v) { out.arguments.push_back({resolve(v, parameters), v.parameter, v.negate}); };
    switch (op.kind) {
    case TransformOp::Kind::Translate:
    case TransformOp::Kind::Scale:
        for (const Value& v : op.vector) add(v);
        break;
    case TransformOp::Kind::Rotate:
        add(op.angle);
        for (const Value& v : op.vector) add(v);
        break;
    case TransformOp::Kind::Quaternion:  // x y z w, as glTF writes it (angle holds w)
        for (const Value& v : op.vector) add(v);
        add(op.angle);
        break;
    case TransformOp::Kind::Matrix:
        for (const Value& v : op.matrix) add(v);
        break;
    }
    return out;
}

// Each parameter of `read` once, in first-read order.
std::vector<std::uint32_t> once(const std::vector<std::uint32_t>& read) {
    std::vector<std::uint32_t> out;
    for (const std::uint32_t p : read)
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    return out;
}

// The walk of traverse.cpp's visit(), writing down what it does.
class Tracer {
public:
    Tracer(std::span<const float> parameters, Trace& trace) : parameters_(parameters), trace_(trace) {}

    void visit(const Node& node) {
        const std::uint32_t index = next_++;
        const std::uint32_t parent = std::exchange(node_, index);
        const std::size_t pathRead = read_.size();
        emit(TraceEvent::Kind::EnterNode);
        push();
        apply(node.transform, stack_);
        MatrixStack edge;  // the node's edge alone, for each draw's `local`
        scene::apply(node.transform, parameters_, edge);
        for (std::uint32_t k = 0; k < node.geometry.size(); ++k) draw(node.geometry[k], k, edge);
        for (const Node& child : node.children) visit(child);
        pop();
        read_.resize(pathRead);
        emit(TraceEvent::Kind::LeaveNode);
        node_ = parent;
    }

private:
    TraceEvent& emit(TraceEvent::Kind kind) {
        trace_.events.push_back({kind, node_, stack_.depth() - 1, {}, {}, stack_.top(), glm::mat4(1.0f), {}});
        return trace_.events.back();
    }
    void push() {
        stack_.push();
        trace_.maxDepth = std::max(trace_.maxDepth, stack_.depth() - 1);
        emit(TraceEvent::Kind::Push);
    }
    void pop() {
        stack_.pop();
        emit(TraceEvent::Kind::Pop);
    }
    // Op by op, with the same apply() traverse uses, so the matrices are its own.
    void apply(const Transform& transform, MatrixStack& stack) {
        for (const TransformOp& op : transform) {
            scene::apply(Transform{op}, parameters_, stack);
            MatrixStack alone;  // the op's own matrix
            scene::apply(Transform{op}, parameters_, alone);
            for (const Value* v : {&op.angle, &op.vector[0], &op.vector[1], &op.vector[2]})
                if (v->parameter) read_.push_back(*v->parameter);
            for (const Value& v : op.matrix)
                if (op.kind == TransformOp::Kind::Matrix && v.parameter) read_.push_back(*v.parameter);
            TraceEvent& e = emit(TraceEvent::Kind::Op);
            e.op = resolved(op, parameters_);
            e.op.matrix = alone.top();
        }
    }
    void draw(const Geometry& g, std::uint32_t k, MatrixStack edge) {
        const std::size_t nodeRead = read_.size();
        const bool own = !g.transform.empty();
        if (own) push();
        apply(g.transform, stack_);
        scene::apply(g.transform, parameters_, edge);
        const glm::mat4& model = stack_.top();
        TraceEvent& e = emit(TraceEvent::Kind::Draw);
        e.draw = {node_, k, g.mesh, g.material, model, normalMatrix(model), glm::determinant(glm::mat3(model)) < 0.0f};
        e.local = edge.top();
        e.parameters = once(read_);
        if (own) pop();
        read_.resize(nodeRead);
    }

    std::span<const float> parameters_;
    Trace& trace_;
    MatrixStack stack_;
    std::uint32_t next_ = 0;  // the preorder index the next node visited takes
    std::uint32_t node_ = 0;  // the node being visited
    std::vector<std::uint32_t> read_;  // parameters read on the path so far
};

}  // namespace

DrawList Trace::draws() const {
    DrawList out;
    for (const TraceEvent& e : events)
        if (e.kind == TraceEvent::Kind::Draw) out.push_back(e.draw);
    return out;
}

Trace traceTraversal(const Scene& scene, std::span<const float> parameters) {
    // traverse() first: what it refuses (a zero axis, naming the node) is refused the same way.
    MatrixStack check;
    (void)traverse(scene, parameters, check);
    Trace trace;
    Tracer(parameters, trace).visit(scene.root);
    return trace;
}

}  // namespace vkphong::scene
