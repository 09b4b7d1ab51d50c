// execute_gl.cpp: runs a GL command list in the current compatibility context, call by call:
// the fixed-function executor of the desktop and headless builds.
#include "core/render/execute.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <glm/gtc/type_ptr.hpp>

#include "core/render/glmath.h"

namespace gt {

void execute(const std::vector<GlCall>& calls, const ExecuteOptions& opt) {
    GLenum matrix_mode = GL_MODELVIEW;
    auto program_for = [&](float which) {
        return which == 2 ? opt.student_program : which != 0 ? opt.phong_program : 0u;
    };
    for (const GlCall& c : calls) {
        if (opt.skip_projection && c.section == GlSection::Projection) continue;
        if (opt.skip_setup && c.section == GlSection::Setup) continue;
        switch (c.fn) {
        case GlFn::ClearColor: glClearColor(c.v[0], c.v[1], c.v[2], c.v[3]); break;
        case GlFn::MatrixMode:
            matrix_mode = c.target;
            glMatrixMode(c.target);
            break;
        case GlFn::LoadIdentity:
            if (matrix_mode == GL_MODELVIEW && opt.modelview_base)
                glLoadMatrixf(glm::value_ptr(*opt.modelview_base));
            else
                glLoadIdentity();
            break;
        case GlFn::Perspective:
            glMultMatrixd(glm::value_ptr(glu_perspective(c.v[0], c.v[1], c.v[2], c.v[3])));
            break;
        case GlFn::LookAt:
            // Exactly what libGLU's gluLookAt does: a float rotation, then glTranslated(-eye).
            glMultMatrixf(glm::value_ptr(
                glu_look_at_rotation(c.v[0], c.v[1], c.v[2], c.v[3], c.v[4], c.v[5], c.v[6], c.v[7], c.v[8])));
            glTranslated(-static_cast<double>(c.v[0]), -static_cast<double>(c.v[1]), -static_cast<double>(c.v[2]));
            break;
        case GlFn::PushMatrix: glPushMatrix(); break;
        case GlFn::PopMatrix: glPopMatrix(); break;
        case GlFn::Rotatef: glRotatef(c.v[0], c.v[1], c.v[2], c.v[3]); break;
        case GlFn::Translatef: glTranslatef(c.v[0], c.v[1], c.v[2]); break;
        case GlFn::Scalef: glScalef(c.v[0], c.v[1], c.v[2]); break;
        case GlFn::Lightfv: glLightfv(c.target, c.pname, c.v.data()); break;
        case GlFn::Lightf: glLightf(c.target, c.pname, c.v[0]); break;
        case GlFn::Materialfv: glMaterialfv(c.target, c.pname, c.v.data()); break;
        case GlFn::Materialf: glMaterialf(c.target, c.pname, c.v[0]); break;
        case GlFn::LightModelfv: glLightModelfv(c.pname, c.v.data()); break;
        case GlFn::LightModeli:
            glLightModeli(c.pname, c.v[0] != 0 ? GL_TRUE : GL_FALSE);
            break;
        case GlFn::Enable: glEnable(c.target); break;
        case GlFn::Disable: glDisable(c.target); break;
        case GlFn::ShadeModel: glShadeModel(c.target); break;
        case GlFn::Clear: glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); break;
        case GlFn::PolygonMode: glPolygonMode(GL_FRONT_AND_BACK, c.target); break;
        case GlFn::PolygonOffset: glPolygonOffset(c.v[0], c.v[1]); break;
        case GlFn::Color3f: glColor3f(c.v[0], c.v[1], c.v[2]); break;
        case GlFn::DrawModel:
            if (opt.draw_model) opt.draw_model();
            break;
        case GlFn::UseProgram: {
            // A program that is not available (0) leaves the model to fixed function.
            const unsigned p = program_for(c.v[0]);
            if (p || c.v[0] == 0) glUseProgram(p);
            break;
        }
        case GlFn::Uniform1i:
            if (const unsigned p = program_for(c.v[1]))
                glUniform1i(glGetUniformLocation(p, c.array_name.c_str()), static_cast<GLint>(c.v[0]));
            break;
        case GlFn::Scissor:
            glScissor(static_cast<GLint>(c.v[0]), static_cast<GLint>(c.v[1]),
                      static_cast<GLsizei>(c.v[2]), static_cast<GLsizei>(c.v[3]));
            break;
        }
    }
}

}  // namespace gt
