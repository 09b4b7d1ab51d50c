/* glu_check.c: holds glu_exact.c (the snippet harness's stand-in for libGLU) to the real
 * libGLU, matrix for matrix. Runs in a GLUT window (it needs a GL context), so
 * test_export_glut.cpp runs it under Xvfb beside the exported programs.
 *
 * Build: cc -std=c99 -Wall -Wextra -Werror -D'GLU_EXACT_NAME(n)=exact_##n' glu_check.c
 *        glu_exact.c -lglut -lGLU -lGL -lm
 * Prints "glu_check: N matrices identical" and exits 0, or names the first difference. */
#include <GL/glut.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void exact_gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar);
void exact_gluLookAt(GLdouble eyex, GLdouble eyey, GLdouble eyez, GLdouble centerx, GLdouble centery,
                     GLdouble centerz, GLdouble upx, GLdouble upy, GLdouble upz);

static unsigned long long seed = 12345;

/* A float in [lo, hi), as the tutor's parameters are floats. */
static float uniform(float lo, float hi)
{
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (float) ((seed >> 40) / 16777216.0);
}

static int same(const char *what, int i, const GLfloat a[16], const GLfloat b[16])
{
    if (memcmp(a, b, 16 * sizeof(GLfloat)) == 0)
        return 1;
    printf("glu_check: %s %d: libGLU and glu_exact.c leave different matrices\n", what, i);
    return 0;
}

int main(int argc, char **argv)
{
    GLfloat a[16], b[16];
    int i, n = 0;

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(32, 32);
    glutCreateWindow("glu_check");
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 2000; ++i) {
        float v[9];
        int k;

        for (k = 0; k < 9; ++k)
            v[k] = uniform(-20, 20);
        v[7] = uniform(-1, 1);
        if (i == 0) { /* eye == center */
            v[3] = v[0];
            v[4] = v[1];
            v[5] = v[2];
        }
        glLoadIdentity();
        if (i % 2)
            glRotatef(uniform(-180, 180), 0.3f, 1.0f, 0.2f); /* not only an identity stack */
        glPushMatrix();
        gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        glGetFloatv(GL_MODELVIEW_MATRIX, a);
        glPopMatrix();
        exact_gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        glGetFloatv(GL_MODELVIEW_MATRIX, b);
        if (!same("gluLookAt", i, a, b))
            return 1;
        ++n;

        {
            const float p[4] = { uniform(1, 179), uniform(0.05f, 20), uniform(0.01f, 5), uniform(6, 1000) };

            glLoadIdentity();
            gluPerspective(p[0], p[1], p[2], p[3]);
            glGetFloatv(GL_MODELVIEW_MATRIX, a);
            glLoadIdentity();
            exact_gluPerspective(p[0], p[1], p[2], p[3]);
            glGetFloatv(GL_MODELVIEW_MATRIX, b);
            if (!same("gluPerspective", i, a, b))
                return 1;
            ++n;
        }
    }
    printf("glu_check: %d matrices identical\n", n);
    return glGetError() == GL_NO_ERROR ? 0 : 1;
}
