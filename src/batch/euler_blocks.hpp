// SPDX-License-Identifier: MIT
// The Euler-angle kernels of one ISA (EulerKernel): the sequence derived once per call, one
// block loop over the lanes functions of src/lanes/euler.hpp. Included by the ISA units after
// blocks.hpp, inside the anonymous namespace.

template <class T, class In, class Out, class Op>
std::size_t euler_kernel(std::size_t i, std::size_t n, int seq, const double* in, double* out) {
    const quatcalc::lanes::EulerSeq s = quatcalc::lanes::euler_seq<T>(seq);
    return blocks<T, false>(i, n, [&](auto, std::size_t j) {
        typename T::V x[In::width], o[Out::width];
        load<T>(In{}, in, j, x);
        if (!T::all(Op::template run<T>(s, x, o))) return false;
        store<T>(Out{}, out, j, o);
        return true;
    });
}

namespace LE_ = quatcalc::lanes;
#define QC_EULER_OP(Name, call)                                                  \
    struct Name {                                                                \
        template <class L>                                                       \
        static typename L::M run(const LE_::EulerSeq& s, const typename L::V* x, \
                                 typename L::V* o) {                             \
            return call;                                                         \
        }                                                                        \
    };
QC_EULER_OP(FromEulerOp, LE_::from_euler_checked<L>(s, x, o))
QC_EULER_OP(MatrixFromEulerOp, LE_::matrix_from_euler_checked<L>(s, x, o))
QC_EULER_OP(ToEulerOp, LE_::to_euler_checked<L>(s, x, o))
#undef QC_EULER_OP
// qc_matrix_to_euler: the nearest rotation's quaternion as qc_from_matrix, then its angles.
struct MatrixToEulerOp {
    template <class L>
    static typename L::M run(const LE_::EulerSeq& s, const typename L::V* R, typename L::V* t) {
        typename L::V q[4];
        const typename L::M ok = LE_::from_matrix_checked<L>(R, q);
        if (!L::all(ok)) return ok;
        return LE_::to_euler_checked<L>(s, q, t);
    }
};

// k with the Euler slots filled.
template <class T>
constexpr quatcalc::batch::Kernels with_euler(quatcalc::batch::Kernels k) {
    k.from_euler_n = euler_kernel<T, Rows<3>, Rows<4>, FromEulerOp>;
    k.to_euler_n = euler_kernel<T, Rows<4>, Rows<3>, ToEulerOp>;
    k.matrix_from_euler_n = euler_kernel<T, Rows<3>, Rows<9>, MatrixFromEulerOp>;
    k.matrix_to_euler_n = euler_kernel<T, Rows<9>, Rows<3>, MatrixToEulerOp>;
    return k;
}
