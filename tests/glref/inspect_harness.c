/* The program around `vkphong inspect --format gl` (docs/cli.md, "inspect"): an OSMesa
 * context (software GL, no window), the state tests/glref/gl_reference.cpp sets, the
 * generated vkphong_clear, vkphong_camera, vkphong_lights and vkphong_scene, and the
 * built-in box and plane drawn exactly as scene::makeBox and makePlane build them.
 * Written to OUT.png, top row first:
 *
 *   vkphong inspect SCENE --format gl > scene.c
 *   cc inspect_harness.c scene.c -lOSMesa -lpng -o harness && ./harness OUT.png W H
 *
 * A scene drawing another mesh does not link (its draw_<mesh> is missing). Faces are
 * flat-shaded, as gl_reference does for directional lights.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <png.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void vkphong_clear(void);
void vkphong_camera(double aspect);
void vkphong_lights(void);
void vkphong_material(int material);
void vkphong_scene(void);

/* A square of side 1 centred at n/2 with normal n, spanned by u and v (cross(u, v) = n):
 * makeBox's addFace, its corners counter-clockwise seen from where n points. */
static void face(const float n[3], const float u[3], const float v[3], float offset) {
    static const float corners[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
    int i, k;
    glNormal3fv(n);
    for (i = 0; i < 6; ++i) {
        float p[3];
        for (k = 0; k < 3; ++k) p[k] = offset * n[k] + 0.5f * (corners[i][0] * u[k] + corners[i][1] * v[k]);
        glVertex3fv(p);
    }
}

/* A mirroring modelview (det < 0) turns the winding: the front face turns with it. */
static void cullBackFaces(void) {
    GLfloat m[16];
    float det;
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    det = m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
          m[8] * (m[1] * m[6] - m[5] * m[2]);
    glEnable(GL_CULL_FACE);
    glFrontFace(det < 0.0f ? GL_CW : GL_CCW);
}

void draw_box(int material) {
    static const float x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
    static const float mx[3] = {-1, 0, 0}, my[3] = {0, -1, 0}, mz[3] = {0, 0, -1};
    vkphong_material(material);
    cullBackFaces();
    glBegin(GL_TRIANGLES);
    face(x, y, z, 0.5f);  /* makeBox's six addFace calls, in its order */
    face(mx, z, y, 0.5f);
    face(y, z, x, 0.5f);
    face(my, x, z, 0.5f);
    face(z, x, y, 0.5f);
    face(mz, y, x, 0.5f);
    glEnd();
}

void draw_plane(int material) {
    static const float x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
    vkphong_material(material);
    glDisable(GL_CULL_FACE);  /* two-sided */
    glBegin(GL_TRIANGLES);
    face(y, z, x, 0.0f);
    glEnd();
}

/* GL's rows are bottom-up; the PNG's top row first. */
static int writePng(const char* path, const unsigned char* bottomUp, int width, int height) {
    png_image image;
    memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = (png_uint_32)width;
    image.height = (png_uint_32)height;
    image.format = PNG_FORMAT_RGBA;
    /* A negative row stride: the buffer's first row is the image's bottom one. */
    return png_image_write_to_file(&image, path, 0, bottomUp, -width * 4, NULL);
}

int main(int argc, char** argv) {
    int width, height;
    unsigned char* pixels;
    OSMesaContext context;
    if (argc != 4 || (width = atoi(argv[2])) <= 0 || (height = atoi(argv[3])) <= 0) {
        fprintf(stderr, "usage: %s OUT.png WIDTH HEIGHT\n", argv[0]);
        return 2;
    }
    pixels = malloc((size_t)width * height * 4);
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!pixels || !context || !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "%s: no OSMesa context\n", argv[0]);
        return 1;
    }
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_FLAT);
    vkphong_clear();
    vkphong_camera((double)width / height);
    vkphong_lights();
    vkphong_scene();
    glFinish();
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "%s: OpenGL reported an error\n", argv[0]);
        return 1;
    }
    if (!writePng(argv[1], pixels, width, height)) {
        fprintf(stderr, "%s: could not write %s\n", argv[0], argv[1]);
        return 1;
    }
    OSMesaDestroyContext(context);
    free(pixels);
    return 0;
}
