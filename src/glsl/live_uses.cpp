#include "live_uses.h"

#include <glslang/MachineIndependent/LiveTraverser.h>

namespace vkphong::glsl {
namespace {

using glslang::TIntermBinary;

int constantIndex(const TIntermBinary& node) {
    const glslang::TIntermConstantUnion* index = node.getRight()->getAsConstantUnion();
    return index ? index->getConstArray()[0].getIConst() : -1;
}

// The components of a uvec4 that `parent` reads from `vector` (its child): one with an
// index or a swizzle, else (the whole vector loaded, an indirect index) all four.
std::set<int> componentsRead(const TIntermNode* parent, const glslang::TIntermTyped* vector) {
    const TIntermBinary* binary = parent ? parent->getAsBinaryNode() : nullptr;
    if (binary && binary->getLeft() == vector && binary->getOp() == glslang::EOpIndexDirect)
        return {constantIndex(*binary)};
    if (binary && binary->getLeft() == vector && binary->getOp() == glslang::EOpVectorSwizzle) {
        std::set<int> components;
        for (const TIntermNode* c : binary->getRight()->getAsAggregate()->getSequence())
            components.insert(c->getAsConstantUnion()->getConstArray()[0].getIConst());
        return components;
    }
    return {0, 1, 2, 3};
}

std::string place(const glslang::TSourceLoc& loc) {
    return loc.name ? std::string(loc.name->c_str()) + ":" + std::to_string(loc.line) : std::string();
}

class Traverser : public glslang::TLiveTraverser {
public:
    Traverser(const glslang::TIntermediate& program, LiveUses& uses)
        : TLiveTraverser(program), uses_(uses) {}

    bool visitBinary(glslang::TVisit, TIntermBinary* node) override {
        if (node->getOp() != glslang::EOpIndexDirectStruct) return true;
        const glslang::TType& type = node->getLeft()->getType();
        const int index = constantIndex(*node);
        if (const glslang::TIntermSymbol* block = node->getLeft()->getAsSymbolNode();
            block && type.getBasicType() == glslang::EbtBlock)
            uses_.blockMembers[block->getName().c_str()].insert(index);
        if (type.isStruct() && type.getTypeName() == "FrameUniforms" && index >= 0 &&
            (*type.getStruct())[index].type->getFieldName() == "counts")
            uses_.countsComponents.merge(componentsRead(getParentNode(), node));
        return true;
    }

    void visitSymbol(glslang::TIntermSymbol* symbol) override {
        uses_.firstUse.emplace(symbol->getName().c_str(), place(symbol->getLoc()));
    }

private:
    LiveUses& uses_;
};

}  // namespace

LiveUses findLiveUses(const glslang::TIntermediate& intermediate) {
    LiveUses uses;
    Traverser traverser(intermediate, uses);
    traverser.pushFunction(intermediate.getEntryPointMangledName().c_str());
    while (!traverser.destinations.empty()) {
        TIntermNode* function = traverser.destinations.back();
        traverser.destinations.pop_back();
        function->traverse(&traverser);
    }
    return uses;
}

}  // namespace vkphong::glsl
