/* glu_exact.c: gluPerspective and gluLookAt for the snippet harness, which links libOSMesa
 * only (libGLU would pull libGL into the process, and the two libraries export the same gl*
 * symbols). The arithmetic is libGLU's own (SGI's reference GLU, Debian's libglu1-mesa 9.0):
 * gluPerspective builds a double matrix from cos/sin; gluLookAt works in float, loads the
 * rotation with glMultMatrixf and then calls glTranslated(-eye). Same operations in the same
 * order give the same bits, so a snippet drawn here is drawn as a student's program draws it;
 * the glut export test checks these two against the real libGLU matrix for matrix.
 *
 * GLU_EXACT_NAME renames the functions, so that check can link them beside the real ones. */
#include <GL/gl.h>
#include <GL/glu.h>

#include <math.h>

#ifndef GLU_EXACT_NAME
#define GLU_EXACT_NAME(name) name
#endif

void GLU_EXACT_NAME(gluPerspective)(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar)
{
    GLdouble m[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
    double radians = fovy / 2 * 3.14159265358979323846 / 180;
    double deltaZ = zFar - zNear;
    double sine = sin(radians);
    double cotangent;

    if (deltaZ == 0 || sine == 0 || aspect == 0)
        return; /* GLU leaves the matrix alone */
    cotangent = cos(radians) / sine;
    m[0][0] = cotangent / aspect;
    m[1][1] = cotangent;
    m[2][2] = -(zFar + zNear) / deltaZ;
    m[2][3] = -1;
    m[3][2] = -2 * zNear * zFar / deltaZ;
    m[3][3] = 0;
    glMultMatrixd(&m[0][0]);
}

static void normalize(float v[3])
{
    float r = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);

    if (r == 0.0)
        return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

static void cross(const float a[3], const float b[3], float out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

void GLU_EXACT_NAME(gluLookAt)(GLdouble eyex, GLdouble eyey, GLdouble eyez, GLdouble centerx,
                               GLdouble centery, GLdouble centerz, GLdouble upx, GLdouble upy,
                               GLdouble upz)
{
    float forward[3], side[3], up[3];
    GLfloat m[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };

    forward[0] = centerx - eyex;
    forward[1] = centery - eyey;
    forward[2] = centerz - eyez;
    up[0] = upx;
    up[1] = upy;
    up[2] = upz;
    normalize(forward);
    cross(forward, up, side); /* side = forward x up */
    normalize(side);
    cross(side, forward, up); /* up = side x forward */
    m[0][0] = side[0];
    m[1][0] = side[1];
    m[2][0] = side[2];
    m[0][1] = up[0];
    m[1][1] = up[1];
    m[2][1] = up[2];
    m[0][2] = -forward[0];
    m[1][2] = -forward[1];
    m[2][2] = -forward[2];
    glMultMatrixf(&m[0][0]);
    glTranslated(-eyex, -eyey, -eyez);
}
