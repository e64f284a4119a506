// Parsing and loading --texture NAME=FILE.png.
#include "tools/user_textures.hpp"
#include "splines/shown_path.hpp"

#include "engine/texture.hpp"
#include "tools/commands.hpp"
#include "tools/input_file.hpp"

#include <algorithm>

namespace knot::cli {

namespace {

std::string slot_names() {
    std::string s;
    for (const TextureSlot& t : demo_texture_slots())
        s += (s.empty() ? "" : ", ") + t.name;
    return s;
}

} // namespace

void add_texture_option(CLI::App* sub, std::vector<std::string>& specs) {
    std::string help =
        "replace one of the demo's textures with a PNG (square, a power of two of 1..1024 "
        "texels a side; repeatable). NAME is one of:";
    for (const TextureSlot& t : demo_texture_slots())
        help += "\n  " + t.name + ": " + t.what;
    sub->add_option("--texture", specs, help)
        ->type_name("NAME=FILE.png")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

UserTextures load_user_textures(const std::vector<std::string>& specs) {
    UserTextures out;
    // Every usage error before any file is read.
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const std::string& spec : specs) {
        const std::size_t eq = spec.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
            throw UsageError("--texture '" + spec + "': expected NAME=FILE.png (NAME one of " +
                             slot_names() + ")");
        std::string name = spec.substr(0, eq);
        const auto& slots = demo_texture_slots();
        if (std::none_of(slots.begin(), slots.end(),
                         [&](const TextureSlot& t) { return t.name == name; }))
            throw UsageError("--texture: the demo has no texture '" + name + "' (one of " +
                             slot_names() + ")");
        for (const auto& p : pairs)
            if (p.first == name) throw UsageError("--texture: '" + name + "' given twice");
        pairs.emplace_back(std::move(name), spec.substr(eq + 1));
    }
    for (const auto& [name, file] : pairs) {
        std::string bytes, why;
        if (!read_input_file(file, static_cast<long long>(kMaxTexturePngBytes), "texture file",
                             bytes, why))
            throw std::runtime_error(shown_path(file) + ": cannot read the texture file: " + why);
        out.emplace(name, decode_texture_png(bytes, file));
    }
    return out;
}

std::vector<std::string> user_texture_files(const std::vector<std::string>& specs) {
    std::vector<std::string> files;
    for (const std::string& spec : specs)
        files.push_back(spec.substr(spec.find('=') + 1)); // npos + 1 == 0: the whole value
    return files;
}

} // namespace knot::cli
