/* Embree 3 (Debian's libembree-dev), called from C, on the mesh and rays that
 * `raytree bench-rays --mesh MESH --export DIR` wrote: the reference rates for raytree's
 * kernels. Camera rays in packets of 8 and 16 (rtcIntersect8/16, marked coherent, the export's
 * order: 8x8 pixel blocks, so 16 consecutive rays are two rows of one block) and one by one
 * (rtcIntersect1); random rays closest hit (rtcIntersect1) and any hit (rtcOccluded1). Rays
 * are the files' f64 values rounded to f32, as Embree takes them. Two threads (OpenMP), each
 * figure the best of REPEAT runs; the lines have bench-rays' form.
 *
 *   cc -O2 -fopenmp bench/embree/embree3.c -lembree3 -o bench/embree/out/embree3
 *   bench/embree/out/embree3 DIR [REPEAT]
 */
#include <embree3/rtcore.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static void *read_file(const char *dir, const char *name, size_t *bytes) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "rb");
  if (!f) {
    fprintf(stderr, "embree3: cannot open %s\n", path);
    exit(2);
  }
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  void *p = malloc(n > 0 ? (size_t)n : 1);
  if (!p || fread(p, 1, (size_t)n, f) != (size_t)n) {
    fprintf(stderr, "embree3: cannot read %s\n", path);
    exit(2);
  }
  fclose(f);
  *bytes = (size_t)n;
  return p;
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

typedef struct {
  float *o, *d; /* n x 3 each */
  size_t n;
} Rays;

static Rays load_rays(const char *dir, const char *name) {
  size_t bytes;
  double *v = read_file(dir, name, &bytes);
  Rays r;
  r.n = bytes / (6 * sizeof(double));
  r.o = malloc(r.n * 3 * sizeof(float));
  r.d = malloc(r.n * 3 * sizeof(float));
  for (size_t i = 0; i < r.n; i++)
    for (int k = 0; k < 3; k++) {
      r.o[3 * i + k] = (float)v[6 * i + k];
      r.d[3 * i + k] = (float)v[6 * i + 3 + k];
    }
  free(v);
  return r;
}

enum Query { SINGLE, OCCLUDED, PACKET8, PACKET16 };

/* One pass over the rays; returns the hits. */
static size_t pass(RTCScene scene, const Rays *r, enum Query q) {
  size_t hits = 0;
  if (q == SINGLE || q == OCCLUDED) {
#pragma omp parallel for schedule(dynamic, 4096) reduction(+ : hits)
    for (size_t i = 0; i < r->n; i++) {
      struct RTCIntersectContext cx;
      rtcInitIntersectContext(&cx);
      struct RTCRayHit rh;
      rh.ray.org_x = r->o[3 * i];
      rh.ray.org_y = r->o[3 * i + 1];
      rh.ray.org_z = r->o[3 * i + 2];
      rh.ray.dir_x = r->d[3 * i];
      rh.ray.dir_y = r->d[3 * i + 1];
      rh.ray.dir_z = r->d[3 * i + 2];
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = INFINITY;
      rh.ray.time = 0.0f;
      rh.ray.mask = 0xFFFFFFFF;
      rh.ray.id = 0;
      rh.ray.flags = 0;
      if (q == OCCLUDED) {
        rtcOccluded1(scene, &cx, &rh.ray);
        hits += rh.ray.tfar < 0.0f; /* set to -inf when occluded */
      } else {
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &cx, &rh);
        hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    }
    return hits;
  }
  size_t w = q == PACKET8 ? 8 : 16;
  size_t packets = (r->n + w - 1) / w;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : hits)
  for (size_t p = 0; p < packets; p++) {
    struct RTCIntersectContext cx;
    rtcInitIntersectContext(&cx);
    cx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    _Alignas(64) int valid[16];
    _Alignas(64) struct RTCRayHit16 rh;
    for (size_t k = 0; k < w; k++) {
      size_t i = p * w + k;
      valid[k] = i < r->n ? -1 : 0;
      if (i >= r->n) i = r->n - 1;
      rh.ray.org_x[k] = r->o[3 * i];
      rh.ray.org_y[k] = r->o[3 * i + 1];
      rh.ray.org_z[k] = r->o[3 * i + 2];
      rh.ray.dir_x[k] = r->d[3 * i];
      rh.ray.dir_y[k] = r->d[3 * i + 1];
      rh.ray.dir_z[k] = r->d[3 * i + 2];
      rh.ray.tnear[k] = 0.0f;
      rh.ray.tfar[k] = INFINITY;
      rh.ray.time[k] = 0.0f;
      rh.ray.mask[k] = 0xFFFFFFFF;
      rh.ray.id[k] = 0;
      rh.ray.flags[k] = 0;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    }
    if (w == 8)
      /* RTCRayHit8's layout is RTCRayHit16's first halves only for the arrays' own
       * lengths: copy into the right struct. */
    {
      _Alignas(32) struct RTCRayHit8 h8;
#define C8(f) memcpy(h8.f, rh.f, 8 * sizeof h8.f[0])
      C8(ray.org_x); C8(ray.org_y); C8(ray.org_z); C8(ray.dir_x); C8(ray.dir_y);
      C8(ray.dir_z); C8(ray.tnear); C8(ray.tfar); C8(ray.time); C8(ray.mask); C8(ray.id);
      C8(ray.flags); C8(hit.geomID);
#undef C8
      rtcIntersect8(valid, scene, &cx, &h8);
      for (size_t k = 0; k < 8; k++) hits += valid[k] && h8.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    } else {
      rtcIntersect16(valid, scene, &cx, &rh);
      for (size_t k = 0; k < 16; k++) hits += valid[k] && rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    }
  }
  return hits;
}

static void report(RTCScene scene, const Rays *r, enum Query q, const char *name, int repeat) {
  double best = INFINITY;
  size_t hits = 0;
  for (int k = 0; k < repeat; k++) {
    double t = now();
    hits = pass(scene, r, q);
    t = now() - t;
    if (t < best) best = t;
  }
  printf("%s %.3f (hits %zu of %zu)\n", name, r->n / best / 1e6, hits, r->n);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: embree3 DIR [REPEAT]\n");
    return 2;
  }
  const char *dir = argv[1];
  int repeat = argc > 2 ? atoi(argv[2]) : 3;
  if (repeat < 1) repeat = 1;
  size_t pb, tb;
  double *pos = read_file(dir, "positions.f64", &pb);
  unsigned *tri = read_file(dir, "triangles.u32", &tb);
  size_t nv = pb / (3 * sizeof(double)), nt = tb / (3 * sizeof(unsigned));
  Rays camera = load_rays(dir, "rays-camera.f64");
  Rays random = load_rays(dir, "rays-random.f64");

  double t = now();
  RTCDevice device = rtcNewDevice(NULL);
  RTCScene scene = rtcNewScene(device);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  float *v = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                     3 * sizeof(float), nv);
  unsigned *ix = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                         3 * sizeof(unsigned), nt);
  for (size_t i = 0; i < 3 * nv; i++) v[i] = (float)pos[i];
  memcpy(ix, tri, nt * 3 * sizeof(unsigned));
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);
  double build = now() - t;
  free(pos);
  free(tri);

  printf("embree3: %zu triangles, scene built in %.3f s, %d threads, best of %d, "
         "native packets of 8: %ld, of 16: %ld\n",
         nt, build, omp_get_max_threads(), repeat,
         (long)rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED),
         (long)rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED));
  report(scene, &camera, PACKET16, "camera_packet16_closest_mrays", repeat);
  report(scene, &camera, PACKET8, "camera_packet8_closest_mrays", repeat);
  report(scene, &camera, SINGLE, "camera_closest_mrays", repeat);
  report(scene, &random, SINGLE, "random_closest_mrays", repeat);
  report(scene, &random, OCCLUDED, "random_any_mrays", repeat);
  printf("build_s %.3f\n", build);
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return 0;
}
