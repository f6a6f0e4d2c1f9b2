#include "gltf_file.h"

#include "glb.h"
#include "gltf_check.h"
#include "json_parse.h"

#include "io/input_file.h"

#include <algorithm>
#include <climits>
#include <map>
#include <stdexcept>
#include <string>

namespace vkphong::scene {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

bool isDataUri(const std::string& uri) { return uri.starts_with("data:"); }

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

// Reads each external uri of `array` ("buffers" or "images") ahead, refusing a missing,
// irregular or short file with its JSON path.
class ReadAhead {
public:
    ReadAhead(const std::filesystem::path& path, Resources& resources, std::vector<std::filesystem::path>& files)
        : file_(path.string()), folder_(path.parent_path()), resources_(resources), files_(files) {}

    void read(const Json& document, const char* array) {
        const auto list = document.find(array);
        if (list == document.end()) return;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const Json& item = (*list)[i];
            const auto uri = item.find("uri");
            if (uri == item.end() || isDataUri(uri->get<std::string>())) continue;
            const std::string where = std::string(array) + "[" + std::to_string(i) + "].uri";
            const auto byteLength = item.find("byteLength");
            readOne(uri->get<std::string>(), where, byteLength == item.end() ? 0 : byteLength->get<std::size_t>());
        }
    }

private:
    // `need`: the buffer's byteLength (0 for an image). A longer file is cut to it, as
    // the specification allows padding and tinygltf wants the exact size.
    void readOne(const std::string& uri, const std::string& where, std::size_t need) {
        const std::filesystem::path path = folder_ / percentDecoded(uri);
        std::string bytes;
        try {
            bytes = io::readInputFile(path);
        } catch (const io::InputFileError& e) {
            fail(file_ + ": " + where + ": " + e.what());
        }
        if (bytes.empty()) fail(file_ + ": " + where + ": " + path.string() + ": the file is empty");
        if (bytes.size() < need) {
            fail(file_ + ": " + where + ": " + path.string() + ": " + std::to_string(bytes.size()) +
                 " bytes, but the buffer's byteLength is " + std::to_string(need));
        }
        if (need) bytes.resize(need);
        Resources::File& entry = resources_.files[tinygltfName(folder_.string(), uri)];
        if (entry.uses++ == 0) entry.bytes = std::move(bytes);
        if (std::find(files_.begin(), files_.end(), path) == files_.end()) files_.push_back(path);
    }

    std::string file_;
    std::filesystem::path folder_;
    Resources& resources_;
    std::vector<std::filesystem::path>& files_;
};

std::string firstLine(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    return line.empty() ? "tinygltf could not read the file" : line;
}

}  // namespace

GltfFile readGltfFile(const std::filesystem::path& path) {
    const std::string file = path.string();
    const std::string bytes = io::readInputFile(path);
    if (bytes.size() > UINT_MAX) fail(file + ": files over 4 GiB are not supported");
    const bool glb = isGlb(bytes);
    const Json document = parseJson(glb ? splitGlb(bytes, file).json : std::string_view(bytes), file);
    checkGltfJson(document, file);

    GltfFile out;
    out.files.push_back(path);
    Resources resources;
    ReadAhead ahead(path, resources, out.files);
    ahead.read(document, "buffers");
    ahead.read(document, "images");

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &resources});
    loader.SetImageLoader(&keepImageEncoded, nullptr);
    std::string err, warn;
    const std::string base = path.parent_path().string();
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok = glb ? loader.LoadBinaryFromMemory(&out.model, &err, &warn,
                                                      reinterpret_cast<const unsigned char*>(bytes.data()), size, base)
                        : loader.LoadASCIIFromString(&out.model, &err, &warn, bytes.data(), size, base);
    if (!ok || !err.empty()) fail(file + ": " + firstLine(err));
    return out;
}

}  // namespace vkphong::scene
