// bf16 products of the rl layer through oneDNN's matmul (bf16 operands, fp32 accumulation and
// output). The fp32 operands are rounded to bf16 (nearest even, vcvtneps2bf16) into per-thread
// buffers at every product; C keeps fp32. oneDNN's primitives are built once per shape and
// thread and cached; each thread runs its products on itself (OpenMP team of one), since the
// two lanes of the SAC update are the threads. Without oneDNN at build time the functions
// report "not compiled" and the callers stay on fp32.
#include "treward/rl/gemm.h"

#include <stdexcept>

#if defined(TREWARD_HAVE_DNNL)
#include <dnnl.hpp>
#include <immintrin.h>
#include <omp.h>

#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>
#endif

namespace treward::rl::gemm::detail {

#if defined(TREWARD_HAVE_DNNL)

namespace {

struct Key {
  int m, n, k, lda, ldb, ldc;
  bool trans_a, trans_b, accumulate;
  bool operator==(const Key& o) const {
    return m == o.m && n == o.n && k == o.k && lda == o.lda && ldb == o.ldb && ldc == o.ldc &&
           trans_a == o.trans_a && trans_b == o.trans_b && accumulate == o.accumulate;
  }
};

struct KeyHash {
  std::size_t operator()(const Key& x) const {
    std::size_t h = 1469598103934665603ull;
    for (int v : {x.m, x.n, x.k, x.lda, x.ldb, x.ldc,
                  (x.trans_a ? 1 : 0) | (x.trans_b ? 2 : 0) | (x.accumulate ? 4 : 0)})
      h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

struct Product {
  dnnl::matmul prim;
  dnnl::memory a, b, c;
};

// A thread's engine, stream, cache and rounding buffers.
struct ThreadState {
  dnnl::engine eng{dnnl::engine::kind::cpu, 0};
  dnnl::stream strm{eng};
  std::unordered_map<Key, Product, KeyHash> cache;
  std::vector<uint16_t> a16, b16;
  ThreadState() { omp_set_num_threads(1); }
};

ThreadState& state() {
  thread_local ThreadState s;
  return s;
}

}  // namespace

__attribute__((target("avx512f,avx512bw,avx512bf16"))) void roundToBf16(const float* x, int rows, int cols, int ld,
                                                                          uint16_t* y) {
  for (int r = 0; r < rows; ++r) {
    const float* xr = x + static_cast<std::ptrdiff_t>(r) * ld;
    uint16_t* yr = y + static_cast<std::ptrdiff_t>(r) * cols;
    int j = 0;
    for (; j + 16 <= cols; j += 16) {
      const __m256bh v = _mm512_cvtneps_pbh(_mm512_loadu_ps(xr + j));
      std::memcpy(yr + j, &v, sizeof v);
    }
    if (j < cols) {  // the tail through a masked load (the rounding is the same instruction)
      const __mmask16 mask = static_cast<__mmask16>((1u << (cols - j)) - 1u);
      const __m256bh v = _mm512_cvtneps_pbh(_mm512_maskz_loadu_ps(mask, xr + j));
      uint16_t tmp[16];
      std::memcpy(tmp, &v, sizeof v);
      std::memcpy(yr + j, tmp, sizeof(uint16_t) * static_cast<std::size_t>(cols - j));
    }
  }
}

bool bf16Compiled() { return true; }

bool cpuHasBf16() {
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512bf16") && __builtin_cpu_supports("avx512f") &&
         __builtin_cpu_supports("avx512bw");
#else
  return false;
#endif
}

void matmulBf16(int m, int n, int k, const float* a, int lda, bool trans_a, const float* b, int ldb,
                bool trans_b, float* c, int ldc, bool accumulate) {
  using dnnl::memory;
  ThreadState& t = state();
  // A and B as stored (rows x cols), rounded into compact bf16 copies
  const int ra = trans_a ? k : m, ca = trans_a ? m : k;
  const int rb = trans_b ? n : k, cb = trans_b ? k : n;
  t.a16.resize(static_cast<std::size_t>(ra) * ca);
  t.b16.resize(static_cast<std::size_t>(rb) * cb);
  roundToBf16(a, ra, ca, lda, t.a16.data());
  roundToBf16(b, rb, cb, ldb, t.b16.data());
  const Key key{m, n, k, ca, cb, ldc, trans_a, trans_b, accumulate};
  auto it = t.cache.find(key);
  if (it == t.cache.end()) {
    const memory::desc amd({m, k}, memory::data_type::bf16, trans_a ? memory::dims{1, ca} : memory::dims{ca, 1});
    const memory::desc bmd({k, n}, memory::data_type::bf16, trans_b ? memory::dims{1, cb} : memory::dims{cb, 1});
    const memory::desc cmd({m, n}, memory::data_type::f32, memory::dims{ldc, 1});
    dnnl::primitive_attr attr;
    if (accumulate) {
      dnnl::post_ops po;
      po.append_sum(1.0f);
      attr.set_post_ops(po);
    }
    const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(amd, bmd, cmd), attr, t.eng);
    Product p{dnnl::matmul(pd), memory(amd, t.eng, DNNL_MEMORY_NONE), memory(bmd, t.eng, DNNL_MEMORY_NONE),
              memory(cmd, t.eng, DNNL_MEMORY_NONE)};
    it = t.cache.emplace(key, std::move(p)).first;
  }
  Product& p = it->second;
  p.a.set_data_handle(t.a16.data());
  p.b.set_data_handle(t.b16.data());
  p.c.set_data_handle(c);
  p.prim.execute(t.strm, {{DNNL_ARG_SRC, p.a}, {DNNL_ARG_WEIGHTS, p.b}, {DNNL_ARG_DST, p.c}});
  t.strm.wait();
}

#else  // no oneDNN in this build

bool bf16Compiled() { return false; }
bool cpuHasBf16() { return false; }
void roundToBf16(const float*, int, int, int, std::uint16_t*) {
  throw std::logic_error("gemm::roundToBf16: this build has no oneDNN (bf16Available() is false)");
}
void matmulBf16(int, int, int, const float*, int, bool, const float*, int, bool, float*, int, bool) {
  throw std::logic_error("gemm::matmulBf16: this build has no oneDNN (bf16Available() is false)");
}

#endif

}  // namespace treward::rl::gemm::detail
