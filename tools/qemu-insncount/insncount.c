// A qemu-user TCG plugin that counts the guest instructions a program executes, for the ARM cost
// figures in docs/performance.md (qemu's timings mean nothing; its instruction count is exact and
// repeatable). Written against QEMU's documented plugin API, version 1 (docs/devel/tcg-plugins.rst;
// Debian 12's qemu-user 7.2 ships no plugin header, so the few declarations used are below).
//
// Counting: when a translation block is translated, an inline "add the block's instruction count
// to the counter" is attached to it, so every execution of the block adds its length. The counter is
// one plain 64-bit integer: exact for single-threaded guests; with several guest threads concurrent
// adds can be lost, so measure with one render thread.
//
//   gcc -O2 -shared -fPIC -fvisibility=hidden insncount.c -o libinsncount.so
//   qemu-aarch64 -plugin ./libinsncount.so -L / ./program args   → "insncount: N" on stderr at exit
#include <inttypes.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define PLUGIN_EXPORT __attribute__((visibility("default")))

typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
struct qemu_info_t;
enum qemu_plugin_op { kInlineAddU64 = 0 };

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id,
                                           void (*cb)(qemu_plugin_id_t, struct qemu_plugin_tb*));
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb* tb, enum qemu_plugin_op op, void* ptr,
                                              uint64_t imm);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, void (*cb)(qemu_plugin_id_t, void*), void* userdata);

PLUGIN_EXPORT int qemu_plugin_version = 1;

static uint64_t executed_instructions;

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  qemu_plugin_register_vcpu_tb_exec_inline(tb, kInlineAddU64, &executed_instructions, qemu_plugin_tb_n_insns(tb));
}

static void report_at_exit(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  fprintf(stderr, "insncount: %" PRIu64 "\n", executed_instructions);
}

PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const struct qemu_info_t* info, int argc, char** argv) {
  (void)info;
  (void)argc;
  (void)argv;
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, report_at_exit, NULL);
  return 0;
}
