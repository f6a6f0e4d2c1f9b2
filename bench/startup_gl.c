/* What bench/startup_bench.py adds to tests/glref/inspect_harness.c to make the OSMesa
 * program it times against `vkphong capture`: one frame of a scene with fixed-function GL
 * (software, no window) written to a PNG, as a whole process, so both pay for loading
 * Mesa and LLVM. The scene is `vkphong inspect SCENE --format gl`; the harness's main
 * draws it, with its box and plane; the sphere and the cylinder are drawn here exactly
 * as scene::makeSphere and makeCylinder build them (48 slices, 24 stacks), from vertex
 * arrays made on first use, smooth-shaded as their normals are. The harness's PNG takes
 * libpng's defaults; compiled with -Dpng_image_write_to_file=startup_gl_write_png it is
 * written as vkphong writes its own (the "up" filter, deflate level 3), so that the two
 * programs do the same work:
 *
 *   vkphong inspect SCENE --format gl > scene.c
 *   cc -O2 -c -Dpng_image_write_to_file=startup_gl_write_png tests/glref/inspect_harness.c
 *   cc -O2 -D_DEFAULT_SOURCE bench/startup_gl.c scene.c inspect_harness.o -lOSMesa -lpng -lm -o startup_gl
 *   ./startup_gl OUT.png WIDTH HEIGHT
 */
#include <GL/gl.h>
#include <png.h>

#include <math.h>
#include <stdio.h>

void vkphong_material(int material);

enum { kSlices = 48, kStacks = 24, kMaxVertices = 4096, kMaxIndices = 16384 };

/* A mesh as vertex arrays: positions and normals interleaved, a triangle list. */
struct Mesh {
    GLfloat vertices[kMaxVertices][6];
    GLuint indices[kMaxIndices];
    int vertexCount, indexCount;
};

static void addVertex(struct Mesh* m, float x, float y, float z, float nx, float ny, float nz) {
    GLfloat* v = m->vertices[m->vertexCount++];
    v[0] = x, v[1] = y, v[2] = z, v[3] = nx, v[4] = ny, v[5] = nz;
}

static void addTriangle(struct Mesh* m, GLuint a, GLuint b, GLuint c) {
    m->indices[m->indexCount++] = a, m->indices[m->indexCount++] = b, m->indices[m->indexCount++] = c;
}

/* Slice j's direction: x = cos, z = -sin, counter-clockwise seen from +y (mesh.cpp). */
static void ring(int j, float* x, float* z) {
    const double a = 2.0 * M_PI * j / kSlices;
    *x = (float)cos(a), *z = (float)-sin(a);
}

static void buildSphere(struct Mesh* m) {
    int i, j;
    for (i = 0; i <= kStacks; ++i) {
        const double polar = M_PI * i / kStacks;
        const float y = (float)cos(polar), r = (float)sin(polar);
        for (j = 0; j <= kSlices; ++j) {
            float x, z, length;
            ring(j, &x, &z);
            length = sqrtf(r * x * r * x + y * y + r * z * r * z);
            addVertex(m, 0.5f * r * x / length, 0.5f * y / length, 0.5f * r * z / length, r * x / length, y / length,
                      r * z / length);
        }
    }
    for (i = 0; i < kStacks; ++i)
        for (j = 0; j < kSlices; ++j) {
            const GLuint at = (GLuint)(i * (kSlices + 1) + j), below = at + kSlices + 1;
            if (i > 0) addTriangle(m, at, below, at + 1);
            if (i < kStacks - 1) addTriangle(m, at + 1, below, below + 1);
        }
}

static void buildCap(struct Mesh* m, float up) {
    const GLuint center = (GLuint)m->vertexCount;
    GLuint j;
    addVertex(m, 0.0f, 0.5f * up, 0.0f, 0.0f, up, 0.0f);
    for (j = 0; j < kSlices; ++j) {
        float x, z;
        ring((int)j, &x, &z);
        addVertex(m, 0.5f * x, 0.5f * up, 0.5f * z, 0.0f, up, 0.0f);
    }
    for (j = 0; j < kSlices; ++j) {
        const GLuint a = center + 1 + j, b = center + 1 + (j + 1) % kSlices;
        if (up > 0) addTriangle(m, center, a, b);
        else addTriangle(m, center, b, a);
    }
}

static void buildCylinder(struct Mesh* m) {
    GLuint j;
    for (j = 0; j <= kSlices; ++j) {
        float x, z;
        ring((int)j, &x, &z);
        addVertex(m, 0.5f * x, -0.5f, 0.5f * z, x, 0.0f, z);
        addVertex(m, 0.5f * x, 0.5f, 0.5f * z, x, 0.0f, z);
    }
    for (j = 0; j < kSlices; ++j) {
        const GLuint bottom = 2 * j, top = bottom + 1;
        addTriangle(m, bottom, bottom + 2, top);
        addTriangle(m, bottom + 2, top + 2, top);
    }
    buildCap(m, 1.0f);
    buildCap(m, -1.0f);
}

/* A closed smooth mesh, built on first use: back faces culled (the scene mirrors
 * nothing), normals per vertex, then the harness's flat shading again. */
static void drawSmooth(struct Mesh* m, void (*build)(struct Mesh*), int material) {
    if (m->vertexCount == 0) build(m);
    vkphong_material(material);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glShadeModel(GL_SMOOTH);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof m->vertices[0], m->vertices[0]);
    glNormalPointer(GL_FLOAT, sizeof m->vertices[0], m->vertices[0] + 3);
    glDrawElements(GL_TRIANGLES, m->indexCount, GL_UNSIGNED_INT, m->indices);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glShadeModel(GL_FLAT);
}

static struct Mesh sphere, cylinder;

void draw_sphere(int material) { drawSmooth(&sphere, buildSphere, material); }
void draw_cylinder(int material) { drawSmooth(&cylinder, buildCylinder, material); }

/* The rows from the image's top one, `stride` bytes apart; 0 if libpng failed. */
static int writeRows(png_structp png, png_infop info, FILE* file, const png_image* image,
                     const unsigned char* top, long stride) {
    png_uint_32 y;
    if (setjmp(png_jmpbuf(png))) return 0;
    png_init_io(png, file);
    png_set_IHDR(png, info, image->width, image->height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_compression_level(png, 3);
    png_write_info(png, info);
    for (y = 0; y < image->height; ++y) png_write_row(png, top + stride * (long)y);
    png_write_end(png, NULL);
    return 1;
}

/* png_image_write_to_file as the harness calls it (one RGBA image, a row stride that is
 * negative for GL's bottom-up rows), written with the libpng settings vkphong's own PNG
 * writer uses: the "up" filter and deflate level 3. */
int startup_gl_write_png(png_imagep image, const char* path, int convert_to_8bit, const void* buffer,
                         png_int_32 row_stride, const void* colormap) {
    const long stride = row_stride;
    /* A negative stride: the buffer's first row is the image's last. */
    const unsigned char* top = (const unsigned char*)buffer + (stride < 0 ? -stride * (long)(image->height - 1) : 0);
    FILE* file = fopen(path, "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    int ok = file && info && writeRows(png, info, file, image, top, stride);
    (void)convert_to_8bit, (void)colormap;
    png_destroy_write_struct(&png, &info);
    if (file && fclose(file) != 0) ok = 0;
    return ok;
}
