/* The C interface of povbench planner plugins (`povbench run --plugin
 * lib.so`). A plugin is a shared library exporting two functions:
 *
 *   uint32_t povbench_plugin_abi_version(void);
 *       returns POVBENCH_PLUGIN_ABI_VERSION as the plugin was built with;
 *       povbench refuses a library whose version differs from its own.
 *   const PovbenchPlannerInfo* povbench_plugin_planners(size_t* count);
 *       the planners the library provides.
 *
 * Plain C so that a plugin can be written in any language with a C FFI and
 * built with any compiler. Images are borrowed for the duration of `act`.
 * Any change to these structs bumps POVBENCH_PLUGIN_ABI_VERSION. */
#ifndef POVBENCH_PLANNERS_PLUGIN_ABI_H_
#define POVBENCH_PLANNERS_PLUGIN_ABI_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define POVBENCH_PLUGIN_ABI_VERSION 1u

/* Bits of PovbenchPlannerInfo.needs. */
#define POVBENCH_NEEDS_LABELS 1u
#define POVBENCH_NEEDS_MASK 2u
#define POVBENCH_NEEDS_DEPTH 4u

typedef struct PovbenchObservation {
  double time; /* s since the episode began */
  double dt;   /* control period, s */
  int32_t width, height;
  const uint8_t* labels; /* class ids; NULL unless needed */
  size_t labels_stride;  /* bytes per row */
  const uint8_t* mask;   /* 255 navigable, 0 not; NULL unless needed */
  size_t mask_stride;
  const float* depth; /* metres along the optical axis, 0 = no return */
  size_t depth_stride;
  /* Pinhole intrinsics and mounting (pitch in radians, down positive). */
  double fx, fy, cx, cy;
  double mount_height, mount_forward, pitch, depth_range;
  /* The goal in the body frame (x forward, y left), m. */
  double goal_x, goal_y, goal_tolerance;
  double v, omega; /* measured */
  double footprint_length, footprint_width;
  double v_max, omega_max, a_max, alpha_max;
} PovbenchObservation;

typedef struct PovbenchAction {
  double v, omega;
} PovbenchAction;

typedef struct PovbenchParam {
  const char* name;
  double default_value, min_value, max_value;
  const char* doc;
} PovbenchParam;

typedef struct PovbenchPlannerInfo {
  const char* type; /* the name suites use */
  const char* description;
  const PovbenchParam* params;
  size_t param_count;
  uint32_t needs; /* POVBENCH_NEEDS_* bits */
  /* Makes one episode's planner from parameter values (in `params` order).
   * Returns NULL and writes a message to `error` on failure. */
  void* (*create)(const double* values, char* error, size_t error_size);
  /* Returns 0 on success; non-zero with a message in `error` on failure
   * (the episode then ends as planner_error). */
  int (*act)(void* planner, const PovbenchObservation* observation,
             PovbenchAction* action, char* error, size_t error_size);
  void (*destroy)(void* planner);
} PovbenchPlannerInfo;

typedef uint32_t (*PovbenchAbiVersionFn)(void);
typedef const PovbenchPlannerInfo* (*PovbenchPlannersFn)(size_t* count);

#ifdef __cplusplus
}
#endif

#endif /* POVBENCH_PLANNERS_PLUGIN_ABI_H_ */
