// execute.cpp: runs a GL command list in the current context, call by call.
#include "execute.h"

#include <GL/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "glmath.h"

namespace gt {

void execute(const std::vector<GlCall>& calls, const ExecuteOptions& opt) {
    GLenum matrix_mode = GL_MODELVIEW;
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
            glMultMatrixd(glm::value_ptr(
                glu_look_at(c.v[0], c.v[1], c.v[2], c.v[3], c.v[4], c.v[5], c.v[6], c.v[7], c.v[8])));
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
        }
    }
}

}  // namespace gt
