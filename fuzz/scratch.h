// What the fuzz targets share: a folder of this process's own for the file an importer
// reads (the importers take paths, not bytes), and limits small enough that every input
// is refused or imported within a few MiB.
#pragma once

#include "import/imported_model.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace vkphong::fuzz {

// The folder, made under TMPDIR at the first call (so parallel fuzz jobs never share
// files) and removed at a normal exit.
const std::filesystem::path& scratchDir();

// Writes the bytes to scratchDir()/name, replacing what was there.
std::filesystem::path writeScratch(std::string_view name, const std::uint8_t* data, std::size_t size);

// Removes scratchDir()/name, so that no input sees the file an earlier input left.
void removeScratch(std::string_view name);

// Limits of a few thousand nodes and triangles; input files capped at 1 MiB.
scene::ImportBudget smallBudget();

// Runs an import. ImportError and std::runtime_error (io::InputFileError, decode
// errors) are the documented refusals of bad input; anything else escapes to libFuzzer
// and is a finding.
template <class Import>
void importOrRefuse(Import&& import) {
    try {
        (void)import();
    } catch (const std::runtime_error&) {
        // a clean refusal (ImportError derives from std::runtime_error)
    }
}

}  // namespace vkphong::fuzz
