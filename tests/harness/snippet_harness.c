/* snippet_harness.c: draws exported snippets the way a student's display function would, in
 * an OSMesa buffer, so test_export_snippets.cpp can hold their pixels to gltutor's own render.
 *
 * Each snippet is compiled unchanged (cc -std=c99 -Wall -Wextra -Werror) as the body of its
 * own function snippet_N() in its own translation unit; a generated table, snippets[], lists
 * them, and all are linked into this one program with glu_exact.c and libOSMesa (no libGL,
 * no libGLU). The snippets call draw_model(), which draws the model given for the job.
 *
 * Usage: snippet_harness JOBS
 *        snippet_harness --matrices CALLS OUT
 * The second form checks glu_exact.c against gltutor's executor matrix for matrix: CALLS has
 * lines "lookat EX EY EZ CX CY CZ UX UY UZ" and "perspective FOVY ASPECT NEAR FAR"; OUT gets,
 * per line, the 16 floats of the matrix each call leaves on an identity stack.
 * JOBS has one job per line: "INDEX WIDTH HEIGHT MESH OUT [VERTEX_SHADER FRAGMENT_SHADER]".
 * MESH is a binary mesh (format below, native byte order); OUT receives WIDTH*HEIGHT*4 bytes
 * of RGBA as glReadPixels returns them (bottom row first). The two shader files, when given,
 * are built into phong_program, which snippets with per-pixel shading use.
 *
 * Mesh file: "GTMESH1\n", then uint32 vertex count V, index count I, group count G and
 * with_materials (1: apply each group's material, as lightposition does), then V*3 float
 * positions, V*3 float normals, I uint32 indices, and G groups of uint32 first, uint32 count,
 * uint32 has_material and 17 floats (ambient, diffuse, specular, emission RGBA, shininess). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void (*snippet_fn)(void);
extern const snippet_fn snippets[];
extern const int snippet_count;

GLuint phong_program; /* what the snippets' glUseProgram(phong_program) uses */
void draw_model(void);

static GLuint model_list;

void draw_model(void)
{
    glCallList(model_list);
}

static void fail(const char *what, const char *detail)
{
    fprintf(stderr, "snippet_harness: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    exit(1);
}

static void *read_file(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    char *data;
    long n;

    if (!f)
        fail("cannot open", path);
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    data = malloc((size_t) n + 1);
    if (!data || fread(data, 1, (size_t) n, f) != (size_t) n)
        fail("cannot read", path);
    data[n] = 0;
    fclose(f);
    *size = (size_t) n;
    return data;
}

/* Compiles the model into a display list exactly as gltutor's render core does. */
static void make_model(const char *path)
{
    size_t size, off = 8, g;
    unsigned char *data = read_file(path, &size);
    uint32_t head[4];
    const float *positions, *normals;
    const uint32_t *indices;

    if (size < 24 || memcmp(data, "GTMESH1\n", 8) != 0)
        fail("not a mesh file", path);
    memcpy(head, data + off, sizeof head);
    off += sizeof head;
    positions = (const float *) (data + off);
    off += (size_t) head[0] * 3 * sizeof(float);
    normals = (const float *) (data + off);
    off += (size_t) head[0] * 3 * sizeof(float);
    indices = (const uint32_t *) (data + off);
    off += (size_t) head[1] * sizeof(uint32_t);
    if (off + (size_t) head[2] * (3 * sizeof(uint32_t) + 17 * sizeof(float)) != size)
        fail("truncated mesh file", path);

    model_list = glGenLists(1);
    glNewList(model_list, GL_COMPILE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glNormalPointer(GL_FLOAT, 0, normals);
    for (g = 0; g < head[2]; ++g) {
        uint32_t grp[3];
        float mat[17];

        memcpy(grp, data + off, sizeof grp);
        off += sizeof grp;
        memcpy(mat, data + off, sizeof mat);
        off += sizeof mat;
        if (head[3] && grp[2]) {
            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat + 4);
            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat + 8);
            glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, mat + 12);
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, mat[16]);
        }
        glDrawElements(GL_TRIANGLES, (GLsizei) grp[1], GL_UNSIGNED_INT, indices + grp[0]);
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glEndList();
    free(data); /* the list holds its own copy */
}

static GLuint make_program(const char *vs_path, const char *fs_path)
{
    size_t n;
    const char *paths[2];
    GLenum kinds[2] = { GL_VERTEX_SHADER, GL_FRAGMENT_SHADER };
    GLuint program = glCreateProgram();
    GLint ok = 0;
    int i;

    paths[0] = vs_path;
    paths[1] = fs_path;
    for (i = 0; i < 2; ++i) {
        char *src = read_file(paths[i], &n);
        GLuint sh = glCreateShader(kinds[i]);
        const char *s = src;

        glShaderSource(sh, 1, &s, NULL);
        glCompileShader(sh);
        glAttachShader(program, sh);
        glDeleteShader(sh);
        free(src);
    }
    glLinkProgram(program);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok)
        fail("the Phong program does not link", vs_path);
    return program;
}

static void run_job(int index, int width, int height, const char *mesh, const char *out,
                    const char *vs, const char *fs)
{
    /* The same context as gltutor's OffscreenContext: compatibility profile, RGBA, 24-bit
     * depth and 8-bit stencil. */
    const int attribs[] = { OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_STENCIL_BITS, 8,           OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                            0 };
    size_t bytes = (size_t) width * (size_t) height * 4;
    unsigned char *buffer = calloc(bytes, 1), *pixels = malloc(bytes);
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
    FILE *f;

    if (index < 0 || index >= snippet_count)
        fail("no such snippet", out);
    if (!ctx || !buffer || !pixels || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, width, height))
        fail("cannot create an OSMesa context", out);
    make_model(mesh);
    phong_program = vs && fs ? make_program(vs, fs) : 0;

    /* A student's display function: the viewport is the window, then the snippet. */
    glViewport(0, 0, width, height);
    snippets[index]();
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    if (glGetError() != GL_NO_ERROR)
        fail("a GL error", out);

    f = fopen(out, "wb");
    if (!f || fwrite(pixels, 1, bytes, f) != bytes || fclose(f) != 0)
        fail("cannot write", out);
    OSMesaDestroyContext(ctx);
    free(buffer);
    free(pixels);
}

static void run_matrices(const char *calls_path, const char *out_path)
{
    const int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0 };
    unsigned char buffer[4 * 4 * 4];
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
    FILE *calls = fopen(calls_path, "r"), *out = fopen(out_path, "wb");
    char line[1024];

    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4))
        fail("cannot create an OSMesa context", NULL);
    if (!calls || !out)
        fail("cannot open", calls_path);
    glMatrixMode(GL_MODELVIEW);
    while (fgets(line, sizeof line, calls)) {
        double v[9];
        GLfloat m[16];

        glLoadIdentity();
        if (sscanf(line, "lookat %lf %lf %lf %lf %lf %lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                   &v[5], &v[6], &v[7], &v[8]) == 9)
            gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        else if (sscanf(line, "perspective %lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3]) == 4)
            gluPerspective(v[0], v[1], v[2], v[3]);
        else
            fail("bad matrix line", line);
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        if (fwrite(m, sizeof m, 1, out) != 1)
            fail("cannot write", out_path);
    }
    fclose(calls);
    if (fclose(out) != 0)
        fail("cannot write", out_path);
    OSMesaDestroyContext(ctx);
}

int main(int argc, char **argv)
{
    char line[8192];
    FILE *jobs;

    if (argc == 4 && strcmp(argv[1], "--matrices") == 0) {
        run_matrices(argv[2], argv[3]);
        return 0;
    }
    if (argc != 2)
        fail("usage: snippet_harness JOBS | --matrices CALLS OUT", NULL);
    jobs = fopen(argv[1], "r");
    if (!jobs)
        fail("cannot open", argv[1]);
    while (fgets(line, sizeof line, jobs)) {
        char mesh[4096], out[4096], vs[4096], fs[4096];
        int index, width, height;
        int n = sscanf(line, "%d %d %d %4095s %4095s %4095s %4095s", &index, &width, &height, mesh,
                       out, vs, fs);

        if (n == 5)
            run_job(index, width, height, mesh, out, NULL, NULL);
        else if (n == 7)
            run_job(index, width, height, mesh, out, vs, fs);
        else if (n > 0)
            fail("bad job line", line);
    }
    fclose(jobs);
    return 0;
}
