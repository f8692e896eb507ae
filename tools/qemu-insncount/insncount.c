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
// With the argument symbols=on, each block also adds to a counter of the function (ELF symbol) its
// first instruction belongs to, printed at exit as "insncount-symbol: N NAME" (self counts, mangled
// names). qemu-user knows only the main program's symbols: code in shared libraries (libc, libm,
// libstdc++) is counted under "(shared libraries)".
//
//   gcc -O2 -shared -fPIC -fvisibility=hidden insncount.c -o libinsncount.so
//   qemu-aarch64 -plugin ./libinsncount.so -L / ./program args   → "insncount: N" on stderr at exit
//   qemu-aarch64 -plugin ./libinsncount.so,symbols=on ...         → also one line per function
#include <inttypes.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PLUGIN_EXPORT __attribute__((visibility("default")))

typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
struct qemu_plugin_insn;
struct qemu_info_t;
enum qemu_plugin_op { kInlineAddU64 = 0 };

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id,
                                           void (*cb)(qemu_plugin_id_t, struct qemu_plugin_tb*));
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb* tb, enum qemu_plugin_op op, void* ptr,
                                              uint64_t imm);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
struct qemu_plugin_insn* qemu_plugin_tb_get_insn(const struct qemu_plugin_tb* tb, size_t idx);
const char* qemu_plugin_insn_symbol(const struct qemu_plugin_insn* insn);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, void (*cb)(qemu_plugin_id_t, void*), void* userdata);

PLUGIN_EXPORT int qemu_plugin_version = 1;

static uint64_t executed_instructions;

// Per-function counters (symbols=on): an open-addressing table of fixed size, filled at translation
// time (qemu-user translates under its mmap lock, one block at a time) and never moved, so the
// inline adds can point into it.
enum { kMaxSymbols = 1 << 16 };
struct SymbolCount {
  char* name;  // NULL: free slot
  uint64_t count;
};
static struct SymbolCount symbol_counts[kMaxSymbols];
static struct SymbolCount overflow_count;  // if the table is full: counted, not lost
static int count_symbols;

static uint64_t name_hash(const char* name) {  // FNV-1a
  uint64_t h = 14695981039346656037ull;
  for (const unsigned char* p = (const unsigned char*)name; *p != 0; ++p) h = (h ^ *p) * 1099511628211ull;
  return h;
}

static struct SymbolCount* symbol_counter(const char* name) {
  if (name == NULL) name = "(shared libraries)";
  for (uint64_t i = name_hash(name), probes = 0; probes < kMaxSymbols; ++i, ++probes) {
    struct SymbolCount* slot = &symbol_counts[i % kMaxSymbols];
    if (slot->name == NULL) {
      slot->name = strdup(name);
      return slot->name != NULL ? slot : &overflow_count;
    }
    if (strcmp(slot->name, name) == 0) return slot;
  }
  return &overflow_count;
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  const size_t n = qemu_plugin_tb_n_insns(tb);
  qemu_plugin_register_vcpu_tb_exec_inline(tb, kInlineAddU64, &executed_instructions, n);
  if (count_symbols && n > 0) {
    struct SymbolCount* counter = symbol_counter(qemu_plugin_insn_symbol(qemu_plugin_tb_get_insn(tb, 0)));
    qemu_plugin_register_vcpu_tb_exec_inline(tb, kInlineAddU64, &counter->count, n);
  }
}

static void report_at_exit(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  fprintf(stderr, "insncount: %" PRIu64 "\n", executed_instructions);
  if (!count_symbols) return;
  for (size_t i = 0; i < kMaxSymbols; ++i) {
    if (symbol_counts[i].name != NULL && symbol_counts[i].count > 0)
      fprintf(stderr, "insncount-symbol: %" PRIu64 " %s\n", symbol_counts[i].count, symbol_counts[i].name);
  }
  if (overflow_count.count > 0)
    fprintf(stderr, "insncount-symbol: %" PRIu64 " (symbol table full)\n", overflow_count.count);
}

PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const struct qemu_info_t* info, int argc,
                                      char** argv) {
  (void)info;
  for (int i = 0; i < argc; ++i) {
    if (strcmp(argv[i], "symbols=on") == 0) {
      count_symbols = 1;
    } else if (strcmp(argv[i], "symbols=off") != 0) {
      fprintf(stderr, "insncount: unknown argument '%s' (expected symbols=on or symbols=off)\n", argv[i]);
      return -1;
    }
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, report_at_exit, NULL);
  return 0;
}
