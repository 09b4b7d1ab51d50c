// execute.cpp: GL's lighting and matrix state followed call by call on the CPU (GlStateTracker).
// The fixed-function executor is in execute_gl.cpp.
#include "core/render/execute.h"

#include <GL/gl.h>  // the enums; the tracker calls no GL
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include "core/render/glmath.h"

namespace gt {

namespace {

// GL's state at context creation (GL 2.1 tables 6.9-6.11): light 0 is white, the others black.
std::array<EyeLight, kMaxLights> default_gl_lights() {
    std::array<EyeLight, kMaxLights> out{};
    for (EyeLight& l : out) {
        l.params = Light{};
        l.position = glm::vec4(0, 0, 1, 0);
        l.spot_direction = glm::vec3(0, 0, -1);
    }
    out[0].params.diffuse = out[0].params.specular = {1, 1, 1, 1};
    return out;
}

Vec4 vec4_of(const GlCall& c) { return {c.v[0], c.v[1], c.v[2], c.v[3]}; }

void apply_material_call(TracedGlState& st, uint32_t face, uint32_t pname, const GlCall& c) {
    for (Material* m : {&st.front, &st.back}) {
        if (face != GL_FRONT_AND_BACK && face != (m == &st.front ? GL_FRONT : GL_BACK)) continue;
        switch (pname) {
        case GL_AMBIENT: m->ambient = vec4_of(c); break;
        case GL_DIFFUSE: m->diffuse = vec4_of(c); break;
        case GL_AMBIENT_AND_DIFFUSE: m->ambient = m->diffuse = vec4_of(c); break;
        case GL_SPECULAR: m->specular = vec4_of(c); break;
        case GL_EMISSION: m->emission = vec4_of(c); break;
        case GL_SHININESS: m->shininess = c.v[0]; break;
        default: break;
        }
    }
}

}  // namespace

GlStateTracker::GlStateTracker(std::optional<glm::mat4> modelview_base)
    : modelview_base_(modelview_base), matrix_mode_(GL_MODELVIEW) {
    st_.lights = default_gl_lights();
}

void GlStateTracker::load_projection(const glm::mat4& m) {
    projection_.back() = m;
    st_.projection = m;
}

glm::mat4& GlStateTracker::top() {
    return matrix_mode_ == GL_PROJECTION ? projection_.back() : modelview_.back();
}

void GlStateTracker::set_material(uint32_t face, const Material& m) {
    for (Material* side : {&st_.front, &st_.back})
        if (face == GL_FRONT_AND_BACK || face == (side == &st_.front ? GL_FRONT : GL_BACK)) *side = m;
}

void GlStateTracker::apply(const GlCall& c) {
    TracedGlState& st = st_;
    auto light_of = [&](const GlCall& call) -> EyeLight* {
        const uint32_t i = call.target - GL_LIGHT0;
        return i < kMaxLights ? &st.lights[i] : nullptr;
    };
    // Mesa keeps its matrices in float and multiplies them in float; gluLookAt and
    // gluPerspective hand it the matrices glmath.h computes.
    switch (c.fn) {
    case GlFn::MatrixMode: matrix_mode_ = c.target; break;
    case GlFn::LoadIdentity:
        top() = matrix_mode_ == GL_MODELVIEW && modelview_base_ ? *modelview_base_ : glm::mat4(1.0f);
        break;
    case GlFn::Perspective:
        top() *= glm::mat4(glu_perspective(c.v[0], c.v[1], c.v[2], c.v[3]));
        break;
    case GlFn::LookAt:
        top() *= glu_look_at_rotation(c.v[0], c.v[1], c.v[2], c.v[3], c.v[4], c.v[5], c.v[6], c.v[7], c.v[8]);
        top() = glm::translate(top(), -glm::vec3(c.v[0], c.v[1], c.v[2]));
        break;
    case GlFn::PushMatrix: {
        auto& stack = matrix_mode_ == GL_PROJECTION ? projection_ : modelview_;
        stack.push_back(stack.back());
        break;
    }
    case GlFn::PopMatrix: {
        auto& stack = matrix_mode_ == GL_PROJECTION ? projection_ : modelview_;
        if (stack.size() > 1) stack.pop_back();  // GL: GL_STACK_UNDERFLOW, no change
        break;
    }
    case GlFn::Rotatef: top() *= gl_rotate(c.v[0], c.v[1], c.v[2], c.v[3]); break;
    case GlFn::Translatef: top() = glm::translate(top(), glm::vec3(c.v[0], c.v[1], c.v[2])); break;
    case GlFn::Scalef: top() = glm::scale(top(), glm::vec3(c.v[0], c.v[1], c.v[2])); break;
    case GlFn::Lightfv:
        if (EyeLight* l = light_of(c)) {
            const glm::mat4& mv = modelview_.back();
            switch (c.pname) {
            case GL_AMBIENT: l->params.ambient = vec4_of(c); break;
            case GL_DIFFUSE: l->params.diffuse = vec4_of(c); break;
            case GL_SPECULAR: l->params.specular = vec4_of(c); break;
            case GL_POSITION:
                l->params.position = vec4_of(c);
                l->position = gl_transform_point(mv, glm::vec4(c.v[0], c.v[1], c.v[2], c.v[3]));
                break;
            case GL_SPOT_DIRECTION:
                // A direction: the upper 3x3 of the modelview, not renormalised.
                l->params.spot_direction = {c.v[0], c.v[1], c.v[2]};
                l->spot_direction = glm::mat3(mv) * glm::vec3(c.v[0], c.v[1], c.v[2]);
                break;
            default: break;
            }
        }
        break;
    case GlFn::Lightf:
        if (EyeLight* l = light_of(c)) {
            switch (c.pname) {
            case GL_SPOT_EXPONENT: l->params.spot_exponent = c.v[0]; break;
            case GL_SPOT_CUTOFF: l->params.spot_cutoff = c.v[0]; break;
            case GL_CONSTANT_ATTENUATION: l->params.constant_attenuation = c.v[0]; break;
            case GL_LINEAR_ATTENUATION: l->params.linear_attenuation = c.v[0]; break;
            case GL_QUADRATIC_ATTENUATION: l->params.quadratic_attenuation = c.v[0]; break;
            default: break;
            }
        }
        break;
    case GlFn::Materialfv:
    case GlFn::Materialf: apply_material_call(st, c.target, c.pname, c); break;
    case GlFn::LightModelfv:
        if (c.pname == GL_LIGHT_MODEL_AMBIENT) st.light_model.ambient = vec4_of(c);
        break;
    case GlFn::LightModeli:
        if (c.pname == GL_LIGHT_MODEL_LOCAL_VIEWER) st.light_model.local_viewer = c.v[0] != 0;
        if (c.pname == GL_LIGHT_MODEL_TWO_SIDE) st.light_model.two_side = c.v[0] != 0;
        break;
    case GlFn::Enable:
    case GlFn::Disable: {
        const bool on = c.fn == GlFn::Enable;
        if (EyeLight* l = light_of(c)) l->enabled = l->params.enabled = on;
        if (c.target == GL_NORMALIZE) st.normalize = on;
        if (c.target == GL_LIGHTING) st.lighting = on;
        break;
    }
    case GlFn::ShadeModel: st.shade_model = c.target == GL_FLAT ? ShadeModel::Flat : ShadeModel::Smooth; break;
    case GlFn::Color3f: st.color = glm::vec4(c.v[0], c.v[1], c.v[2], 1.0f); break;
    case GlFn::UseProgram: st.per_pixel = c.v[0] != 0; break;
    case GlFn::DrawModel:
    case GlFn::ClearColor:
    case GlFn::Clear:
    case GlFn::PolygonMode:
    case GlFn::PolygonOffset:
    case GlFn::Uniform1i:
    case GlFn::Scissor: break;  // no lighting state
    }
    st.projection = projection_.back();
    st.modelview = modelview_.back();
}

TracedGlState trace_gl_state(const std::vector<GlCall>& calls) {
    GlStateTracker t;
    TracedGlState at_draw;
    bool drawn = false;
    for (const GlCall& c : calls) {
        t.apply(c);
        if (c.fn == GlFn::DrawModel && !drawn) {
            drawn = true;
            at_draw = t.state();
        }
    }
    TracedGlState out = t.state();
    out.draws_model = drawn;
    out.projection = drawn ? at_draw.projection : glm::mat4(1.0f);
    out.modelview = drawn ? at_draw.modelview : glm::mat4(1.0f);
    return out;
}

}  // namespace gt
