// fuzz_obj.cpp: libFuzzer target for the OBJ/MTL loader. Any bytes must either load into a
// finite, indexed mesh or throw ModelError with one line.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/models/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // The loader reads files (it resolves mtllib beside the model), so the input becomes one.
    static const std::string dir = [] {
        char tmpl[] = "/tmp/gltutor-fuzz-XXXXXX";
        return std::string(mkdtemp(tmpl));
    }();
    const std::string path = dir + "/input.obj";
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    // Half the inputs also serve as the MTL file the OBJ may name.
    if (size > 0 && data[0] % 2) {
        std::ofstream mtl(dir + "/input.mtl", std::ios::binary | std::ios::trunc);
        mtl.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    } else {
        std::remove((dir + "/input.mtl").c_str());
    }
    try {
        const gt::Mesh m = gt::load_obj_model(path);
        if (m.indices.size() % 3 != 0 || m.positions.size() != m.normals.size()) __builtin_trap();
        for (uint32_t i : m.indices)
            if (i >= m.vertex_count()) __builtin_trap();
        for (float f : m.positions)
            if (!std::isfinite(f)) __builtin_trap();
        for (float f : m.normals)
            if (!std::isfinite(f)) __builtin_trap();
    } catch (const gt::ModelError& e) {
        if (std::string(e.what()).find('\n') != std::string::npos) __builtin_trap();
    }
    return 0;
}
