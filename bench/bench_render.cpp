// bench_render.cpp: the cost of the render core. Renders the default screen view headless at
// three sizes, beside a baseline in the same run that draws the same triangles with hand-written
// GL calls and no core, and prints the ratio of the medians (goal: <= 1.1).
#include <benchmark/benchmark.h>

#include <GL/gl.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "core/render/offscreen.h"
#include "core/render/render.h"

using namespace gt;

namespace {

void BM_Core(benchmark::State& st) {
    const int w = static_cast<int>(st.range(0)), h = static_cast<int>(st.range(1));
    OffscreenContext ctx(w, h);
    Renderer r;
    const Scene s = default_scene(Tutor::LightMaterial);
    r.draw_screen_view(s, {0, 0, w, h});  // warm the cache: geometry is built once
    glFinish();
    for (auto _ : st) {
        r.draw_screen_view(s, {0, 0, w, h});
        glFinish();
    }
    r.clear_cache();
}

// The same frame, written as a student would write it by hand.
void BM_Baseline(benchmark::State& st) {
    const int w = static_cast<int>(st.range(0)), h = static_cast<int>(st.range(1));
    OffscreenContext ctx(w, h);
    const Scene s = default_scene(Tutor::LightMaterial);
    Renderer loader;
    const Mesh& m = loader.mesh(s.model);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m.positions.data());
    glNormalPointer(GL_FLOAT, 0, m.normals.data());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glEndList();
    const glm::mat4 proj = projection_matrix(s.camera, static_cast<float>(w) / h);
    const glm::mat4 view = view_matrix(s.camera);
    const Light& l = s.lights[0];
    for (auto _ : st) {
        glViewport(0, 0, w, h);
        glClearColor(0.2f, 0.2f, 0.2f, 1);
        glEnable(GL_DEPTH_TEST);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(glm::value_ptr(proj));
        glLightfv(GL_LIGHT0, GL_AMBIENT, l.ambient.data());
        glLightfv(GL_LIGHT0, GL_DIFFUSE, l.diffuse.data());
        glLightfv(GL_LIGHT0, GL_SPECULAR, l.specular.data());
        glMaterialfv(GL_FRONT, GL_AMBIENT, s.front.ambient.data());
        glMaterialfv(GL_FRONT, GL_DIFFUSE, s.front.diffuse.data());
        glMaterialfv(GL_FRONT, GL_SPECULAR, s.front.specular.data());
        glMaterialf(GL_FRONT, GL_SHININESS, s.front.shininess);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s.light_model.ambient.data());
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixf(glm::value_ptr(view));
        glLightfv(GL_LIGHT0, GL_POSITION, l.position.data());
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glCallList(list);
        glFinish();
    }
    glDeleteLists(list, 1);
    loader.clear_cache();
}

void sizes(benchmark::internal::Benchmark* b) {
    b->Args({268, 256})->Args({1280, 720})->Args({1920, 1080});
    b->Repetitions(15)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond)->MinTime(0.2);
}

BENCHMARK(BM_Baseline)->Apply(sizes);
BENCHMARK(BM_Core)->Apply(sizes);

}  // namespace

// Collects the medians, then prints core / baseline per size.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    std::map<std::string, double> medians;
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs)
            if (r.aggregate_name == "median") medians[r.run_name.function_name + "/" + r.run_name.args] = r.GetAdjustedRealTime();
    }
};

int main(int argc, char** argv) {
    // Core and baseline interleaved run by run, so that a noisy machine (software GL shares the
    // CPUs with everything else) slows both alike rather than one of them.
    std::vector<char*> args(argv, argv + argc);
    std::string interleave = "--benchmark_enable_random_interleaving=true";
    bool given = false;
    for (int i = 1; i < argc; ++i) given |= std::string(argv[i]).starts_with("--benchmark_enable_random_interleaving");
    if (!given) args.insert(args.begin() + 1, interleave.data());
    int n = static_cast<int>(args.size());
    benchmark::Initialize(&n, args.data());
    RatioReporter rep;
    benchmark::RunSpecifiedBenchmarks(&rep);
    for (const char* size : {"268/256", "1280/720", "1920/1080"}) {
        const auto c = rep.medians.find(std::string("BM_Core/") + size);
        const auto b = rep.medians.find(std::string("BM_Baseline/") + size);
        if (c == rep.medians.end() || b == rep.medians.end()) continue;
        std::printf("render-core ratio %-10s core %.3f ms, baseline %.3f ms, ratio %.3f\n", size,
                    c->second, b->second, c->second / b->second);
    }
    benchmark::Shutdown();
    return 0;
}
