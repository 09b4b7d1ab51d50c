// sweep.cpp: render each cell in its own OSMesa context, on as many threads as asked.
#include "core/image/sweep.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/render/offscreen.h"
#include "core/state/params.h"
#include "core/render/render.h"
#include "core/image/text.h"

namespace gt {

namespace {

struct Target {
    const ParamDesc* p = nullptr;
    int component = -1;  // -1: every component gets the value (a grey for colours)
};

Target resolve(const std::string& path) {
    Target t;
    t.p = find_param(path);
    if (!t.p && !path.empty() && path.back() == ']') {
        const auto b = path.rfind('[');
        if (b != std::string::npos) {
            t.p = find_param(path.substr(0, b));
            const std::string idx = path.substr(b + 1, path.size() - b - 2);
            t.component = (!idx.empty() && std::all_of(idx.begin(), idx.end(), ::isdigit)) ? std::stoi(idx) : -2;
            if (t.p && (t.component < 0 || t.component >= t.p->count))
                throw std::invalid_argument("--param " + path + ": component out of range; " + t.p->path +
                                            " has " + std::to_string(t.p->count));
        }
    }
    if (!t.p || t.p->kind != ParamKind::Float)
        throw std::invalid_argument("--param " + path +
                                    ": not a numeric parameter (e.g. material.front.shininess, "
                                    "lights[0].spot_cutoff, lights[0].position[0])");
    return t;
}

Scene with_value(const SweepRequest& rq, const Target& t, float v) {
    Scene s = rq.base;
    float* f = t.p->floats(s);
    for (int c = 0; c < t.p->count; ++c)
        if (t.component < 0 ? !(t.p->count == 4 && c == 3) : c == t.component) f[c] = t.p->clamp(v);
    return s;
}

}  // namespace

float sweep_value(const SweepRequest& rq, int i) {
    if (rq.steps <= 1) return rq.from;
    return rq.from + (rq.to - rq.from) * static_cast<float>(i) / static_cast<float>(rq.steps - 1);
}

void validate_sweep(const SweepRequest& rq) {
    const Target t = resolve(rq.param);
    if (rq.steps < 1 || rq.steps > 256) throw std::invalid_argument("--steps " + std::to_string(rq.steps) + ": legal: 1..256");
    if (rq.columns < 1 || rq.columns > rq.steps)
        throw std::invalid_argument("--cols " + std::to_string(rq.columns) + ": legal: 1.." + std::to_string(rq.steps));
    for (float v : {rq.from, rq.to})
        if (!t.p->in_range(v)) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
            throw std::invalid_argument(std::string(v == rq.from ? "--from " : "--to ") + buf + ": out of range for " +
                                        t.p->path + "; legal: " + t.p->range_text());
        }
    if (rq.cell_width < 16 || rq.cell_height < 16 || rq.cell_width > 4096 || rq.cell_height > 4096)
        throw std::invalid_argument("--size: each side of a cell must be 16..4096 pixels");
}

Image render_sweep(const SweepRequest& rq) {
    validate_sweep(rq);
    const Target t = resolve(rq.param);
    const int label_h = std::max(18, rq.cell_height / 10);
    const int cols = rq.columns, rows = (rq.steps + cols - 1) / cols;
    Image sheet;
    sheet.width = cols * rq.cell_width;
    sheet.height = rows * (rq.cell_height + label_h);
    sheet.rgba.assign(static_cast<size_t>(sheet.width) * sheet.height * 4, 0);
    for (size_t i = 3; i < sheet.rgba.size(); i += 4) sheet.rgba[i] = 255;

    std::vector<Image> cells(static_cast<size_t>(rq.steps));
    std::atomic<int> next{0};
    std::vector<std::string> errors(static_cast<size_t>(std::max(1, rq.threads)));
    auto worker = [&](int id) {
        try {
            OffscreenContext ctx(rq.cell_width, rq.cell_height);
            Renderer r;
            for (int i = next++; i < rq.steps; i = next++) {
                const Scene s = with_value(rq, t, sweep_value(rq, i));
                const Viewport vp{0, 0, rq.cell_width, rq.cell_height};
                if (rq.world)
                    r.draw_world_view(s, vp, WorldCamera{});
                else
                    r.draw_screen_view(s, vp);
                cells[static_cast<size_t>(i)] = ctx.read_pixels();
            }
            r.clear_cache();
        } catch (const std::exception& e) {
            errors[static_cast<size_t>(id)] = e.what();
        }
    };
    std::vector<std::thread> pool;
    for (int i = 0; i < std::max(1, rq.threads); ++i) pool.emplace_back(worker, i);
    for (auto& th : pool) th.join();
    for (const auto& e : errors)
        if (!e.empty()) throw std::runtime_error(e);

    const uint8_t white[3] = {235, 235, 235};
    // The last part of the path keeps labels short: "shininess = 16.00".
    std::string name = t.component >= 0 ? rq.param : t.p->path;
    if (auto dot = name.rfind('.'); dot != std::string::npos) name = name.substr(dot + 1);
    for (int i = 0; i < rq.steps; ++i) {
        const int cx = (i % cols) * rq.cell_width, cy = (i / cols) * (rq.cell_height + label_h);
        const Image& c = cells[static_cast<size_t>(i)];
        for (int y = 0; y < c.height; ++y)
            std::memcpy(sheet.at(cx, cy + y), c.at(0, y), static_cast<size_t>(c.width) * 4);
        char label[128];
        std::snprintf(label, sizeof label, "%s = %.2f", name.c_str(), static_cast<double>(t.p->clamp(sweep_value(rq, i))));
        draw_text(sheet, cx + 4, cy + rq.cell_height + 2, label, label_h * 0.8f, white);
    }
    return sheet;
}

}  // namespace gt
