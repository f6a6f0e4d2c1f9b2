// The interface table is the one description of the host's side: docs/shaders.md's
// table says the same, row for row, and the built-in shaders (shared.h's GLSL
// declarations) declare exactly its push constants, descriptors and vertex inputs.
#include "render/shader_files.h"
#include "shader_interface_table.h"

#include "glsl/glsl_compiler.h"

#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace vkphong::render {
namespace {

using Row = std::vector<std::string>;  // a table row's cells

std::string readDoc() {
    std::ifstream in(VKPHONG_SHADERS_DOC);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

Row cellsOf(const std::string& line) {
    Row cells;
    std::istringstream parts(line.substr(1));  // after the leading '|'
    for (std::string cell; std::getline(parts, cell, '|');) {
        const std::size_t first = cell.find_first_not_of(' ');
        cells.push_back(first == std::string::npos ? "" : cell.substr(first, cell.find_last_not_of(' ') - first + 1));
    }
    return cells;
}

// The body rows of the table whose header is `header`.
std::vector<Row> docTable(const std::string& text, const std::string& header) {
    std::vector<Row> rows;
    const std::size_t start = text.find(header);
    if (start == std::string::npos) return rows;
    std::istringstream lines(text.substr(start));
    std::string line;
    std::getline(lines, line);  // header
    std::getline(lines, line);  // |---|...
    while (std::getline(lines, line) && line.starts_with("|")) rows.push_back(cellsOf(line));
    return rows;
}

std::string typeCell(const BindingRow& b) {
    const std::string type(glsl::describe(b.type)), size = std::to_string(b.size);
    if (b.type == glsl::DescriptorType::UniformBuffer) return type + " of " + size + " bytes";
    if (!b.array.empty()) return type + ": " + std::string(b.array) + "[] of " + size + "-byte elements";
    return type;
}

// The interface table as the doc should show it.
std::vector<Row> expectedRows() {
    std::vector<Row> rows;
    const auto row = [&](const char* kind, std::string where, std::string_view type, std::string_view name,
                         std::string_view what) {
        rows.push_back({kind, std::move(where), std::string(type), std::string(name), std::string(what)});
    };
    const auto at = [](const char* what, uint32_t n) { return what + std::to_string(n); };
    for (const PushMemberRow& m : kPushMembers) row("push constant", at("offset ", m.offset), m.type, m.name, m.what);
    const auto bindings = [&](const BindingRow& b) {
        // append(), not "-" + to_string(): GCC 12 warns falsely (-Wrestrict) on the operator+.
        const std::string last = b.bindings > 1 ? std::string("-").append(std::to_string(b.binding + b.bindings - 1)) : "";
        row("descriptor", at("set ", b.set) + at(" binding ", b.binding) + last, typeCell(b), b.name, b.what);
    };
    for (const BindingRow& b : kBindings) bindings(b);
    for (const BindingRow& b : kPlaygroundBindings) bindings(b);
    for (const AttributeRow& a : kAttributes) row("vertex input", at("location ", a.location), a.type, a.name, a.what);
    const OutputRow& c = kColorOutput;
    row("colour output", at("location ", c.location), c.type, c.name, c.what);
    return rows;
}

// One markdown line, whatever padding the doc's cells have.
std::string line(const Row& cells) {
    std::string text = "|";
    for (const std::string& cell : cells) text += " " + cell + " |";
    return text;
}

TEST(InterfaceTable, shadersDocShowsTheTableRowForRow) {
    const std::string header = "| interface | where | type | name | what |";
    std::vector<std::string> doc, table;
    for (const Row& row : docTable(readDoc(), header)) doc.push_back(line(row));
    for (const Row& row : expectedRows()) table.push_back(line(row));
    ASSERT_FALSE(doc.empty()) << VKPHONG_SHADERS_DOC << " has no \"" << header << "\" table";
    EXPECT_EQ(doc, table);
}

// A row the GLSL side lacks would never be checked against a shader; one it adds would
// be refused in the built-in shaders themselves.
TEST(InterfaceTable, builtInShadersDeclareExactlyTheTablesRows) {
    const glsl::CompileResult vert = compileShaderFile(glsl::builtinShaderDir() / "phong.vert");
    ASSERT_TRUE(vert.ok()) << vert.errors.front();
    const glsl::ShaderInterface& shader = vert.shaderInterface;

    std::set<std::tuple<std::string, uint32_t, std::string>> push, pushRows;
    for (const glsl::PushMember& m : shader.push) push.insert({m.name, m.offset, m.type});
    for (const PushMemberRow& m : kPushMembers) pushRows.insert({std::string(m.name), m.offset, std::string(m.type)});
    EXPECT_EQ(push, pushRows);
    EXPECT_EQ(shader.pushBlock, kPushBlock);

    // The fragment shader alone samples the texture: the two stages together use every binding.
    const glsl::CompileResult frag = compileShaderFile(glsl::builtinShaderDir() / "phong.frag");
    ASSERT_TRUE(frag.ok()) << frag.errors.front();
    std::set<std::tuple<uint32_t, uint32_t, glsl::DescriptorType, std::string>> descriptors, bindingRows;
    for (const glsl::Descriptor& d : shader.descriptors) descriptors.insert({d.set, d.binding, d.type, d.name});
    for (const glsl::Descriptor& d : frag.shaderInterface.descriptors) descriptors.insert({d.set, d.binding, d.type, d.name});
    for (const BindingRow& b : kBindings) bindingRows.insert({b.set, b.binding, b.type, std::string(b.name)});
    EXPECT_EQ(descriptors, bindingRows);

    std::set<std::pair<uint32_t, std::string>> inputs, attributeRows;
    for (const glsl::StageVariable& v : shader.inputs) inputs.insert({v.location, v.type});
    for (const AttributeRow& a : kAttributes) attributeRows.insert({a.location, std::string(a.type)});
    EXPECT_EQ(inputs, attributeRows);
}

}  // namespace
}  // namespace vkphong::render
