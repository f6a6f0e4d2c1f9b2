#include "gltf/gltf_file.h"

#include "data_uri.h"
#include "file_reference.h"
#include "gltf/glb.h"
#include "gltf/gltf_check.h"
#include "gltf/gltf_reader_error.h"
#include "gltf/gltf_texture.h"
#include "gltf/gltf_texture_info.h"
#include "import/json_parse.h"

#include "io/confine.h"
#include "io/input_file.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <map>
#include <stdexcept>
#include <string>

namespace vkphong::import {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

// The uri a decoded data: URI is given to tinygltf under: no relative uri decodes to a NUL.
const std::string kDataName = std::string("vkphong-data-uri", 16) + '\0';

// "http:", "https:", "file:"...: a scheme of two letters at least ("C:" is a drive).
std::string schemeOf(const std::string& uri) {
    const std::size_t colon = uri.find(':');
    if (colon == std::string::npos || colon < 2) return {};
    const auto schemeChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.'; };
    if (!std::isalpha(static_cast<unsigned char>(uri[0])) || !std::all_of(uri.begin(), uri.begin() + colon, schemeChar)) return {};
    return uri.substr(0, colon + 1);
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// What a relative uri names: RFC 3986 percent-decoding ("my%20file.bin"); '+' stays.
std::string percentDecoded(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && hexDigit(uri[i + 1]) >= 0 && hexDigit(uri[i + 2]) >= 0) {
            out.push_back(static_cast<char>(hexDigit(uri[i + 1]) * 16 + hexDigit(uri[i + 2])));
            i += 2;
        } else {
            out.push_back(uri[i]);
        }
    }
    return out;
}

// The name tinygltf asks its ReadWholeFile for: its own decoding of the uri (which
// also turns '+' into a space), joined to the base folder as it joins them.
std::string tinygltfName(const std::string& base, const std::string& uri) {
    std::string decoded;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            decoded.push_back(' ');
        } else if (uri[i] == '%' && uri.size() > i + 2) {
            const int hi = std::max(hexDigit(uri[i + 1]), 0), lo = std::max(hexDigit(uri[i + 2]), 0);
            decoded.push_back(static_cast<char>(hi * 16 + lo));
            i += 2;
        } else {
            decoded.push_back(uri[i]);
        }
    }
    if (base.empty()) return decoded;
    return base.back() == '/' ? base + decoded : base + "/" + decoded;
}

// External files read ahead, under the names tinygltf will ask for.
struct Resources {
    struct File {
        std::string bytes;
        int uses = 0;  // two buffers or images may name one file
    };
    std::map<std::string, File> files;
};

bool fileExists(const std::string&, void*) { return true; }  // reading says whether
std::string expandFilePath(const std::string& path, void*) { return path; }
bool writeWholeFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& name, void* user) {
    auto& files = static_cast<Resources*>(user)->files;
    const auto it = files.find(name);
    if (it == files.end()) {
        *err = "not read ahead";
        return false;
    }
    out->assign(it->second.bytes.begin(), it->second.bytes.end());
    if (--it->second.uses == 0) files.erase(it);  // no second copy held longer than needed
    return true;
}

// Images are kept encoded, as read: the importer decodes those a material uses
// (gltf_texture.cpp), and the rest cost no more than their bytes.
bool keepImageEncoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    return true;
}

// Reads each uri of `array` ("buffers" or "images") ahead: an external file is read,
// refused when missing, irregular or short, with its JSON path (an image is warned
// about instead, and left without bytes); a data: URI is decoded
// here, in one pass, and replaced in `document` by a name tinygltf asks the reader for,
// so tinygltf never sees (nor copies, nor echoes) the payload.
class ReadAhead {
public:
    ReadAhead(const std::filesystem::path& path, const LiftedDataUris& lifted, Resources& resources, GltfFile& out)
        : file_(path.string()), folder_(path.parent_path()), lifted_(lifted), resources_(resources), out_(out) {}

    void read(Json& document, const char* array) {
        const auto list = document.find(array);
        if (list == document.end()) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            Json& item = (*list)[i];
            const auto uri = item.find("uri");
            if (uri == item.end()) continue;
            const std::string where = std::string(array) + "[" + std::to_string(i) + "].uri";
            const auto byteLength = item.find("byteLength");
            const std::size_t need = byteLength == item.end() ? 0 : byteLength->get<std::size_t>();
            image_ = std::string(array) == "images";
            try {
                readUri(*uri, where, need);
            } catch (const UnreadImage& e) {
                // A missing or broken image leaves its maps off (gltf_texture.h) rather than
                // refusing the model; tinygltf is asked for a name never read ahead, and
                // gives the image no bytes.
                out_.warnings.push_back(std::string(e.what()) + ": " + kLeftOff);
                *uri = kDataName + where;
                ++replaced_;
            }
        }
    }

    // Whether a data: URI was replaced (and the document must be given to tinygltf anew).
    bool replacedAny() const { return replaced_ > 0; }

private:
    void readUri(Json& uri, const std::string& where, std::size_t need) {
        const std::string& value = uri.get_ref<const std::string&>();
        if (const std::optional<std::string_view> liftedUri = lifted_.find(value)) {
            uri = decodeOne(*liftedUri, where, need);
            ++replaced_;
        } else if (isDataUri(value)) {
            uri = decodeOne(value, where, need);
            ++replaced_;
        } else {
            readOne(uri.get<std::string>(), where, need);
        }
    }

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        vkphong::import::fail(file_ + ": " + where + ": " + what);
    }

    // An image that is missing, empty, remote or a broken data: URI is not read (a
    // warning); a buffer is refused. Limits and the confine fence refuse either.
    struct UnreadImage : std::runtime_error {
        using std::runtime_error::runtime_error;
    };
    [[noreturn]] void failUnlessImage(const std::string& where, const std::string& what) const {
        if (image_) throw UnreadImage(file_ + ": " + where + ": " + what);
        fail(where, what);
    }

    // Whether `path` does not exist (one outside the confine fence counts as there: it
    // is refused whether or not it exists).
    static bool missing(const std::filesystem::path& path) {
        try {
            std::error_code ec;
            return !std::filesystem::exists(io::confinedPath(path), ec);
        } catch (const io::InputFileError&) {
            return false;
        }
    }

    // The payload's bytes under a name no relative uri decodes to (a NUL in a path).
    std::string decodeOne(std::string_view uri, const std::string& where, std::size_t need) {
        std::string bytes;
        try {
            bytes = decodeDataUri(uri);
        } catch (const std::runtime_error& e) {
            failUnlessImage(where, e.what());
        }
        if (bytes.size() < need) {
            fail(where, "the data: URI holds " + std::to_string(bytes.size()) + " bytes, but the buffer's byteLength is " +
                            std::to_string(need));
        }
        if (bytes.empty()) failUnlessImage(where, "the data: URI holds no bytes");
        const std::string name = kDataName + where;
        keep(tinygltfName(folder_.string(), name), std::move(bytes), need);
        return name;
    }

    // `need`: the buffer's byteLength (0 for an image). A longer file is cut to it, as
    // the specification allows padding and tinygltf wants the exact size.
    void readOne(const std::string& uri, const std::string& where, std::size_t need) {
        if (const std::string scheme = schemeOf(uri); !scheme.empty()) {
            const bool remote = scheme == "http:" || scheme == "https:" || scheme == "ftp:";
            failUnlessImage(where, remote ? "remote URIs are not fetched (" + inQuotes(uri) + ")"
                                          : "URIs of scheme " + inQuotes(scheme) + " are not read (only paths and data: URIs)");
        }
        const FileReference reference = resolveFileReference(folder_, percentDecoded(uri));
        const std::filesystem::path& path = reference.path;
        std::string bytes;
        try {
            bytes = io::readInputFile(path);
        } catch (const io::InputFileError& e) {
            if (missing(path)) failUnlessImage(where, e.what());
            fail(where, e.what());
        }
        if (bytes.empty()) failUnlessImage(where, path.string() + ": the file is empty");
        if (bytes.size() < need) {
            fail(where, path.string() + ": " + std::to_string(bytes.size()) + " bytes, but the buffer's byteLength is " +
                            std::to_string(need));
        }
        if (reference.warning) out_.warnings.push_back(file_ + ": " + where + ": " + *reference.warning);
        keep(tinygltfName(folder_.string(), uri), std::move(bytes), need);
        if (std::find(out_.files.begin(), out_.files.end(), path) == out_.files.end()) out_.files.push_back(path);
    }

    void keep(const std::string& name, std::string bytes, std::size_t need) {
        if (need) bytes.resize(need);
        Resources::File& entry = resources_.files[name];
        if (entry.uses++ == 0) entry.bytes = std::move(bytes);
    }

    std::string file_;
    std::filesystem::path folder_;
    const LiftedDataUris& lifted_;
    Resources& resources_;
    GltfFile& out_;
    std::size_t replaced_ = 0;
    bool image_ = false;  // reading "images" (else "buffers")
};

// A GLB of `json` and the original BIN chunk, for tinygltf after data: URIs were replaced.
std::string rebuiltGlb(const std::string& json, std::string_view bin) {
    const auto word = [](std::uint32_t v) {
        return std::string{char(v & 0xFF), char(v >> 8 & 0xFF), char(v >> 16 & 0xFF), char(v >> 24)};
    };
    std::string padded = json;
    padded.resize((padded.size() + 3) / 4 * 4, ' ');
    const std::size_t binBytes = bin.data() ? 8 + (bin.size() + 3) / 4 * 4 : 0;
    std::string out = "glTF" + word(2) + word(std::uint32_t(12 + 8 + padded.size() + binBytes));
    out += word(std::uint32_t(padded.size())) + "JSON" + padded;
    if (bin.data()) {
        out += word(std::uint32_t((bin.size() + 3) / 4 * 4)) + std::string("BIN\0", 4);
        out.append(bin);
        out.resize(out.size() + (4 - bin.size() % 4) % 4, '\0');
    }
    return out;
}

// The JSON tinygltf was given, parsed again to find where its message points (only
// when it refused the file: the document is not kept while tinygltf reads).
Json documentGiven(const std::string& bytes, bool glb, const std::string& file) {
    return parseJson(glb ? splitGlb(bytes, file).json : std::string_view(bytes), file);
}

// The document, its long data: URIs lifted out (data_uri.h); a syntax error is reported
// from the text as written, so that its line:column is the file's.
Json parseLifted(const LiftedDataUris& lifted, std::string_view json, const std::string& file) {
    if (lifted.uris.empty()) return parseJson(json, file);
    try {
        return parseJson(lifted.json, file);
    } catch (const std::runtime_error&) {
        return parseJson(json, file);
    }
}

// An empty file, or a .glb without the magic, is named so (not parsed as JSON: "1:1: syntax error").
void checkContainer(const std::filesystem::path& path, std::string_view bytes, bool glb) {
    if (bytes.empty()) fail(path.string() + ": the file is empty");
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    if (extension == ".glb" && !glb) fail(path.string() + ": not a GLB file (it does not start with \"glTF\")");
}

}  // namespace

GltfFile readGltfFile(const std::filesystem::path& path) {
    const std::string file = path.string();
    std::string bytes = io::readInputFile(path);
    if (bytes.size() > UINT_MAX) fail(file + ": files over 4 GiB are not supported");
    const bool glb = isGlb(bytes);
    checkContainer(path, bytes, glb);
    const GlbChunks chunks = glb ? splitGlb(bytes, file) : GlbChunks{std::string_view(bytes), {}};
    const LiftedDataUris lifted = liftDataUris(chunks.json);
    Json document = parseLifted(lifted, chunks.json, file);
    GltfFile out;
    out.warnings = dropUnnamedTextures(document, file);
    const bool dropped = !out.warnings.empty();
    const std::vector<std::string> checked = checkGltfJson(document, file);
    out.warnings.insert(out.warnings.end(), checked.begin(), checked.end());
    out.files.push_back(path);
    Resources resources;
    ReadAhead ahead(path, lifted, resources, out);
    ahead.read(document, "buffers");
    ahead.read(document, "images");
    if (ahead.replacedAny() || dropped) {  // tinygltf reads the document without its payloads
        const std::string json = document.dump();
        bytes = glb ? rebuiltGlb(json, chunks.bin) : json;
    }
    document = Json();

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &resources});
    loader.SetImageLoader(&keepImageEncoded, nullptr);
    std::string err, warn;
    const std::string base = path.parent_path().string();
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok = glb ? loader.LoadBinaryFromMemory(&out.model, &err, &warn,
                                                      reinterpret_cast<const unsigned char*>(bytes.data()), size, base)
                        : loader.LoadASCIIFromString(&out.model, &err, &warn, bytes.data(), size, base);
    // Not `!err.empty()`: tinygltf also reports an optional property it wrongly requires
    // (a skin's inverseBindMatrices) there, and still reads the file.
    if (!ok) fail(readerError(err, documentGiven(bytes, glb, file), file));
    for (tinygltf::Image& image : out.model.images) {
        if (image.uri.starts_with(kDataName)) image.uri.clear();  // as tinygltf leaves a data: URI's
    }
    return out;
}

}  // namespace vkphong::import
