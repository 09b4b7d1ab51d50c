// bench_models.cpp: the cost of the models layer: loading the two classic OBJ models (parse,
// pre-scan, smoothing, unitize) and tessellating the teapot at 8, 16 and 32 per patch side.
// Registered into gltutor_bench, whose main() lives in bench_render.cpp.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "core/models/mesh.h"

using namespace gt;

namespace {

void BM_LoadObj(benchmark::State& st, const char* name) {
    std::string path;
    try {
        path = classic_model_path(name);  // the project's copy, beside the benchmark's build
    } catch (const ModelError& e) {
        st.SkipWithError(e.what());
        return;
    }
    size_t triangles = 0;
    for (auto _ : st) {
        Mesh m = load_obj_model(path);
        triangles = m.triangle_count();
        benchmark::DoNotOptimize(m.positions.data());
    }
    st.counters["triangles"] = static_cast<double>(triangles);
    st.SetBytesProcessed(static_cast<int64_t>(st.iterations()) *
                         static_cast<int64_t>(std::filesystem::file_size(path)));
}

void BM_Teapot(benchmark::State& st) {
    const int tess = static_cast<int>(st.range(0));
    size_t triangles = 0;
    for (auto _ : st) {
        Mesh m = make_builtin_model("teapot", tess);
        triangles = m.triangle_count();
        benchmark::DoNotOptimize(m.positions.data());
    }
    st.counters["triangles"] = static_cast<double>(triangles);
}

}  // namespace

BENCHMARK_CAPTURE(BM_LoadObj, soccerball, "soccerball")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadObj, al, "al")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Teapot)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);
