/* SPDX-License-Identifier: MIT */
/* quatcalc._ext: the numpy semantics of the element-wise functions in C, so that a call costs
 * a fraction of a microsecond and no Python code runs per element.
 *
 * apply(fid, inputs, outs[, ints]) converts the inputs (real numbers -> float64, TypeError
 * naming the argument otherwise), passes NULL for an optional output given as False (and
 * leaves it out of the result), broadcasts their leading axes by numpy's rules, allocates
 * or checks the outputs, copies an input whose memory overlaps an output (unless it is exactly
 * that output: in-place use), and runs either the function's C batch form (when every input
 * is either one element or a C-contiguous array of the full leading shape, and the library has
 * that form) or its element kernel over the leading axes. The C functions are not linked: bind()
 * receives their addresses from the ctypes-loaded library, so QUATCALC_LIBRARY decides which
 * library runs. A failing status calls the hook set by set_fail(), which raises the package's
 * exception. The per-function parts (signatures, kernels, shapes) are _ext_table.h, generated
 * from include/quatcalc.h.
 *
 * Two fused forms spare quatcalc.Rotation a numpy pass over the whole array (at n = 1e6 a pass
 * costs as much as the C call): reorder() converts scalar-last <-> scalar-first while it copies
 * and then normalizes each block in cache; row_norms() keeps only the norm of each row of a
 * vector output (the rotation angle |Log q|). */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <math.h>
#include <numpy/arrayobject.h>
#include <stdint.h>
#include <string.h>

#include "quatcalc.h"

#define QCX_MAX 8
#if defined(__GNUC__)
/* a signature in the table that differs from the header's declaration does not compile */
#define QCX_CHECK_TYPE(t, fn) \
    _Static_assert(__builtin_types_compatible_p(t, __typeof__(&fn)), #fn " signature");
#else
#define QCX_CHECK_TYPE(t, fn)
#endif

typedef int32_t (*qcx_elem)(char* const* in, const long* iv, char* const* out);
typedef int32_t (*qcx_batch)(size_t n, char* const* in, const long* iv, char* const* out,
                             size_t* first_bad, size_t* n_bad);
typedef struct {
    unsigned mask; /* bit k: input k is batched (n elements), else one element */
    int fid;       /* the batch function's index (its address must be bound) */
    int nout;     /* the outputs it writes: the element function's first nout (the rest optional) */
    unsigned opt; /* bit k: its output k may be NULL (not wanted) */
    qcx_batch call;
} qcx_variant;
typedef struct {
    const char* name;
    int nin, nint, nout;
    const char* in_names[QCX_MAX];
    int in_nd[QCX_MAX];
    npy_intp in_dims[QCX_MAX][3];
    const char* out_names[QCX_MAX];
    int out_nd[QCX_MAX];
    npy_intp out_dims[QCX_MAX][3];
    const char* out_types; /* per output: d float64, i int32, b bool */
    const char* out_opt;   /* per output: 1 when the C function takes NULL for it */
    qcx_elem elem;
    int nvar;
    qcx_variant var[4];
} qcx_entry;

/* A series function: arrays of n elements (t, q, ...) plus fixed-shape arguments, called once
   per series over any leading axes. */
typedef int32_t (*qcx_scall)(size_t n, char* const* in, const long* iv, char* const* out,
                             size_t* first_bad, size_t* n_bad);
typedef struct {
    const char* name;
    int nin, nint, nout;
    const char* in_names[QCX_MAX];
    int in_nd[QCX_MAX];
    npy_intp in_dims[QCX_MAX][3];
    const char* in_n; /* per input: 1 when it holds n elements, 0 for one element */
    const char* out_names[QCX_MAX];
    int out_nd[QCX_MAX];
    npy_intp out_dims[QCX_MAX][3];
    const char* out_types; /* per output: d float64, i int32 */
    const char* out_n;
    const char* out_opt;
    int report; /* the C function reports first_bad / n_bad */
    qcx_scall call;
} qcx_sentry;

static PyObject* qcx_fail_hook;

#include "_ext_table.h"

static int qcx_is_real_kind(char k) { return k == 'f' || k == 'i' || k == 'u'; }

/* A list or tuple of exactly one vector element's Python floats or ints ([1.0, 0, 0, 0]) as a
   new array, without numpy's conversion machinery (which costs several times the call); NULL
   without an error for anything else (bools, strings, nested lists, ...), which takes the
   general path. */
static PyArrayObject* qcx_small_sequence(PyObject* obj, int nd, const npy_intp* edims, int extra) {
    if (nd != 1 || extra || !(PyList_CheckExact(obj) || PyTuple_CheckExact(obj))) return NULL;
    Py_ssize_t m = PySequence_Fast_GET_SIZE(obj);
    if (m != edims[0] || m > 16) return NULL;
    PyObject** items = PySequence_Fast_ITEMS(obj);
    double v[16];
    for (Py_ssize_t i = 0; i < m; ++i) {
        if (PyFloat_CheckExact(items[i])) {
            v[i] = PyFloat_AS_DOUBLE(items[i]);
        } else if (PyLong_CheckExact(items[i])) { /* not bool: numpy makes those dtype bool */
            v[i] = PyLong_AsDouble(items[i]);
            if (v[i] == -1.0 && PyErr_Occurred()) { /* beyond double: numpy's path decides */
                PyErr_Clear();
                return NULL;
            }
        } else {
            return NULL;
        }
    }
    npy_intp dim = m;
    PyArrayObject* a = (PyArrayObject*)PyArray_SimpleNew(1, &dim, NPY_DOUBLE);
    if (a) memcpy(PyArray_DATA(a), v, (size_t)m * sizeof(double));
    return a;
}

/* The input as an aligned float64 array whose element (its last nd axes) is contiguous. */
static PyArrayObject* qcx_input(PyObject* obj, const char* fname, const char* argname, int nd,
                                const npy_intp* edims, int extra) {
    PyArrayObject* a;
    if (PyArray_CheckExact(obj) && PyArray_TYPE((PyArrayObject*)obj) == NPY_DOUBLE &&
        PyArray_ISALIGNED((PyArrayObject*)obj) && PyArray_ISNOTSWAPPED((PyArrayObject*)obj)) {
        Py_INCREF(obj);
        a = (PyArrayObject*)obj;
    } else if (PyFloat_CheckExact(obj)) {
        a = (PyArrayObject*)PyArray_SimpleNew(0, NULL, NPY_DOUBLE);
        if (!a) return NULL;
        *(double*)PyArray_DATA(a) = PyFloat_AS_DOUBLE(obj);
    } else if ((a = qcx_small_sequence(obj, nd, edims, extra)) != NULL) {
        return a; /* a list or tuple of one element's floats: already its shape, contiguous */
    } else {
        if (PyErr_Occurred()) return NULL;
        if (obj == Py_None) {
            PyErr_Format(PyExc_TypeError, "%s: argument %s is None (expected real numbers)", fname,
                         argname);
            return NULL;
        }
        PyArrayObject* raw = (PyArrayObject*)PyArray_FROM_O(obj);
        if (!raw) {
            if (PyErr_ExceptionMatches(PyExc_ValueError) ||
                PyErr_ExceptionMatches(PyExc_TypeError)) {
                PyObject *t, *v, *tb;
                PyErr_Fetch(&t, &v, &tb);
                PyErr_Format(PyExc_TypeError,
                             "%s: argument %s is not an array of real numbers (%S)", fname, argname,
                             v ? v : Py_None);
                Py_XDECREF(t);
                Py_XDECREF(v);
                Py_XDECREF(tb);
            }
            return NULL;
        }
        char kind = PyArray_DESCR(raw)->kind;
        if (!qcx_is_real_kind(kind)) {
            PyErr_Format(PyExc_TypeError, "%s: argument %s must be real numbers, not dtype %S",
                         fname, argname, (PyObject*)PyArray_DESCR(raw));
            Py_DECREF(raw);
            return NULL;
        }
        a = (PyArrayObject*)PyArray_FromAny((PyObject*)raw, PyArray_DescrFromType(NPY_DOUBLE), 0, 0,
                                            NPY_ARRAY_ALIGNED | NPY_ARRAY_FORCECAST, NULL);
        Py_DECREF(raw);
        if (!a) return NULL;
    }
    int ndim = PyArray_NDIM(a);
    npy_intp* dims = PyArray_DIMS(a);
    int ok = ndim >= nd + extra;
    for (int j = 0; ok && j < nd; ++j) ok = dims[ndim - nd + j] == edims[j];
    if (!ok && nd == 2 && ndim >= 1 + extra && dims[ndim - 1] == edims[0] * edims[1]) {
        /* a matrix may come flat: (..., 9) for (..., 3, 3) */
        npy_intp nd2[NPY_MAXDIMS + 1];
        memcpy(nd2, dims, (size_t)(ndim - 1) * sizeof(npy_intp));
        nd2[ndim - 1] = edims[0];
        nd2[ndim] = edims[1];
        PyArray_Dims shape = {nd2, ndim + 1};
        PyArrayObject* r = (PyArrayObject*)PyArray_Newshape(a, &shape, NPY_CORDER);
        Py_DECREF(a);
        if (!r) return NULL;
        a = r;
        ndim += 1;
        dims = PyArray_DIMS(a);
        ok = 1;
    }
    if (!ok) {
        PyObject* shape = PyObject_GetAttrString((PyObject*)a, "shape");
        char want[64] = "";
        for (int j = 0; j < nd; ++j)
            snprintf(want + strlen(want), sizeof want - strlen(want), "%s%ld", j ? ", " : "",
                     (long)edims[j]);
        PyErr_Format(PyExc_ValueError, "%s: argument %s has shape %S, expected (..., %s%s%s)%s",
                     fname, argname, shape, extra ? "n" : "", extra && nd ? ", " : "", want,
                     nd || extra ? "" : " (a number per element)");
        Py_XDECREF(shape);
        Py_DECREF(a);
        return NULL;
    }
    /* the element's own axes must be contiguous: the kernels read it with memcpy */
    npy_intp want = sizeof(double);
    for (int j = nd - 1; j >= 0; --j) {
        if (PyArray_STRIDES(a)[ndim - nd + j] != want && dims[ndim - nd + j] > 1) {
            PyArrayObject* c = (PyArrayObject*)PyArray_NewCopy(a, NPY_CORDER);
            Py_DECREF(a);
            return c;
        }
        want *= dims[ndim - nd + j];
    }
    return a;
}

/* [lo, hi) of the bytes an array touches */
static void qcx_extent(PyArrayObject* a, char** lo, char** hi) {
    char *l = PyArray_BYTES(a), *h = l;
    for (int j = 0; j < PyArray_NDIM(a); ++j) {
        npy_intp d = PyArray_DIMS(a)[j], s = PyArray_STRIDES(a)[j];
        if (d == 0) {
            *lo = *hi = l;
            return;
        }
        if (s < 0)
            l += (d - 1) * s;
        else
            h += (d - 1) * s;
    }
    *lo = l;
    *hi = h + PyArray_ITEMSIZE(a);
}

static int qcx_overlap(PyArrayObject* a, PyArrayObject* b) {
    char *al, *ah, *bl, *bh;
    qcx_extent(a, &al, &ah);
    qcx_extent(b, &bl, &bh);
    return al < bh && bl < ah;
}

/* numpy's broadcasting of the inputs' leading axes (input k has lnd[k] of them), aligned at the
   right, into lead[0 .. L); -1 with a ValueError naming the input that does not fit. */
static int qcx_broadcast(const char* fname, const char* const* names, PyArrayObject* const* a,
                         const int* lnd, int nin, int L, npy_intp* lead) {
    for (int j = 0; j < L; ++j) lead[j] = 1;
    for (int k = 0; k < nin; ++k)
        for (int j = 0; j < lnd[k]; ++j) {
            npy_intp d = PyArray_DIMS(a[k])[j], *t = &lead[L - lnd[k] + j];
            if (d == *t || d == 1) continue;
            if (*t == 1) {
                *t = d;
                continue;
            }
            PyObject* shape = PyObject_GetAttrString((PyObject*)a[k], "shape");
            PyErr_Format(PyExc_ValueError,
                         "%s: the leading axes of argument %s (shape %S) do not broadcast with "
                         "the others'",
                         fname, names[k], shape);
            Py_XDECREF(shape);
            return -1;
        }
    return 0;
}

/* Output k (not False): a new array of shape dims[0 .. nd) for None, else the caller's out=
   checked (a numpy array of the type exactly, C-contiguous, writeable, of that shape or, for a
   matrix element (the last two axes), flat (..., 9); apart from the outputs before it). A new
   reference, or NULL with the error. */
static PyArrayObject* qcx_out(const char* fname, const char* const* onames, int k, PyObject* ob,
                              char t, int nd, const npy_intp* dims, int matrix,
                              PyArrayObject* const* o, const int* given) {
    int typenum = t == 'd' ? NPY_DOUBLE : t == 'b' ? NPY_BOOL : NPY_INT32;
    if (ob == Py_None) return (PyArrayObject*)PyArray_SimpleNew(nd, (npy_intp*)dims, typenum);
    const char* nm = onames[k];
    if (!PyArray_Check(ob)) {
        PyErr_Format(PyExc_TypeError, "%s: %s= must be a numpy array, not %s", fname, nm,
                     Py_TYPE(ob)->tp_name);
        return NULL;
    }
    PyArrayObject* oa = (PyArrayObject*)ob;
    if (PyArray_TYPE(oa) != typenum || !PyArray_ISNOTSWAPPED(oa)) {
        PyErr_Format(PyExc_ValueError,
                     "%s: %s= has dtype %S, expected %s (no conversion: the result is written "
                     "in place)",
                     fname, nm, (PyObject*)PyArray_DESCR(oa),
                     t == 'd'   ? "float64"
                     : t == 'b' ? "bool"
                                : "int32");
        return NULL;
    }
    if (!PyArray_IS_C_CONTIGUOUS(oa)) {
        PyErr_Format(PyExc_ValueError, "%s: %s= must be C-contiguous", fname, nm);
        return NULL;
    }
    if (!PyArray_ISWRITEABLE(oa)) {
        PyErr_Format(PyExc_ValueError, "%s: %s= is read-only", fname, nm);
        return NULL;
    }
    int same = PyArray_NDIM(oa) == nd;
    for (int j = 0; same && j < nd; ++j) same = PyArray_DIMS(oa)[j] == dims[j];
    int flat = !same && matrix && PyArray_NDIM(oa) == nd - 1 &&
               PyArray_DIMS(oa)[nd - 2] == dims[nd - 2] * dims[nd - 1];
    for (int j = 0; flat && j < nd - 2; ++j) flat = PyArray_DIMS(oa)[j] == dims[j];
    if (!same && !flat) {
        PyObject* have = PyObject_GetAttrString(ob, "shape");
        PyObject* want = PyTuple_New(nd);
        for (int j = 0; want && j < nd; ++j) PyTuple_SET_ITEM(want, j, PyLong_FromSsize_t(dims[j]));
        PyErr_Format(PyExc_ValueError, "%s: %s= has shape %S, expected %S", fname, nm, have, want);
        Py_XDECREF(have);
        Py_XDECREF(want);
        return NULL;
    }
    for (int j = 0; j < k; ++j)
        if (given[j] && qcx_overlap(oa, o[j])) {
            PyErr_Format(PyExc_ValueError, "%s: outputs %s= and %s= overlap", fname, onames[j], nm);
            return NULL;
        }
    Py_INCREF(ob);
    return oa;
}

/* An output as returned: a plain Python number (float, bool, int) for a single element
   without out=, else the array. */
static PyObject* qcx_value(const qcx_entry* e, int k, int L, int given, PyArrayObject* o) {
    if (L == 0 && e->out_nd[k] == 0 && !given) {
        char t = e->out_types[k];
        return t == 'b'   ? PyBool_FromLong(*(npy_bool*)PyArray_DATA(o))
               : t == 'd' ? PyFloat_FromDouble(*(double*)PyArray_DATA(o))
                          : PyLong_FromLong(*(int32_t*)PyArray_DATA(o));
    }
    Py_INCREF(o);
    return (PyObject*)o;
}

static PyObject* qcx_apply(PyObject* self, PyObject* const* args, Py_ssize_t nargs) {
    (void)self;
    if (nargs < 3 || nargs > 5 || !PyTuple_Check(args[1]) || !PyTuple_Check(args[2])) {
        PyErr_SetString(PyExc_TypeError, "apply(fid, inputs, outs[, ints[, out_names]])");
        return NULL;
    }
    long fid = PyLong_AsLong(args[0]);
    if (fid < 0 || fid >= QCX_NFUNCTIONS || !qcx_table[fid].elem) {
        if (!PyErr_Occurred())
            PyErr_SetString(PyExc_ValueError, "apply: not an element-wise function");
        return NULL;
    }
    const qcx_entry* e = &qcx_table[fid];
    if (!qcx_fn[fid]) {
        PyErr_Format(PyExc_NotImplementedError, "quatcalc: %s is not in the loaded library",
                     e->name);
        return NULL;
    }
    PyObject *ins = args[1], *outs = args[2];
    if (PyTuple_GET_SIZE(ins) != e->nin || PyTuple_GET_SIZE(outs) != e->nout) {
        PyErr_Format(PyExc_TypeError, "%s: %d inputs and %d outputs expected", e->name, e->nin,
                     e->nout);
        return NULL;
    }
    /* the names errors give the outputs: the caller's keywords (a batch form's), else the C names
     */
    const char* onames[QCX_MAX];
    for (int k = 0; k < e->nout; ++k) {
        onames[k] = e->out_names[k];
        if (nargs == 5 && PyTuple_Check(args[4]) && PyTuple_GET_SIZE(args[4]) == e->nout) {
            onames[k] = PyUnicode_AsUTF8(PyTuple_GET_ITEM(args[4], k));
            if (!onames[k]) return NULL;
        }
    }
    long iv[QCX_MAX] = {0};
    if (e->nint) {
        if (nargs < 4 || !PyTuple_Check(args[3]) || PyTuple_GET_SIZE(args[3]) != e->nint) {
            PyErr_Format(PyExc_TypeError, "%s: %d integer arguments expected", e->name, e->nint);
            return NULL;
        }
        /* the wrappers checked each against its C type's range (int32, uint64, ...): the low
           64 bits carry it, and the kernel casts to the C type */
        for (int j = 0; j < e->nint; ++j) {
            unsigned long long u = PyLong_AsUnsignedLongLongMask(PyTuple_GET_ITEM(args[3], j));
            if (u == (unsigned long long)-1 && PyErr_Occurred()) return NULL;
            iv[j] = (long)u;
        }
    }
    PyArrayObject *a[QCX_MAX] = {0}, *o[QCX_MAX] = {0};
    int given[QCX_MAX] = {0}, skip[QCX_MAX] = {0}, nskip = 0;
    PyObject* result = NULL;
    int lnd[QCX_MAX] = {0};
    int L = 0;
    npy_intp lead[NPY_MAXDIMS];
    for (int k = 0; k < e->nin; ++k) {
        a[k] = qcx_input(PyTuple_GET_ITEM(ins, k), e->name, e->in_names[k], e->in_nd[k],
                         e->in_dims[k], 0);
        if (!a[k]) goto done;
        lnd[k] = PyArray_NDIM(a[k]) - e->in_nd[k];
        if (lnd[k] > L) L = lnd[k];
    }
    if (L > NPY_MAXDIMS - 3) {
        PyErr_Format(PyExc_ValueError, "%s: too many leading axes", e->name);
        goto done;
    }
    if (qcx_broadcast(e->name, e->in_names, a, lnd, e->nin, L, lead)) goto done;
    npy_intp N = 1;
    for (int j = 0; j < L; ++j) N *= lead[j];
    /* outputs: fresh, or the caller's checked out= */
    for (int k = 0; k < e->nout; ++k) {
        PyObject* ob = PyTuple_GET_ITEM(outs, k);
        int nd = e->out_nd[k];
        char t = e->out_types[k];
        npy_intp dims[NPY_MAXDIMS];
        memcpy(dims, lead, (size_t)L * sizeof(npy_intp));
        for (int j = 0; j < nd; ++j) dims[L + j] = e->out_dims[k][j];
        if (ob == Py_False) {
            /* an optional output not wanted: NULL to C, left out of the result */
            if (e->out_opt[k] != '1') {
                PyErr_Format(PyExc_TypeError, "%s: %s=False: this output is not optional", e->name,
                             onames[k]);
                goto done;
            }
            skip[k] = 1;
            ++nskip;
            continue;
        }
        o[k] = qcx_out(e->name, onames, k, ob, t, L + nd, dims, nd == 2, o, given);
        if (!o[k]) goto done;
        given[k] = ob != Py_None;
    }
    /* an input sharing memory with an out= is copied first, unless it is that very array
       (same bytes, same layout: in-place use, element by element) */
    for (int k = 0; k < e->nout; ++k) {
        if (!given[k]) continue;
        for (int j = 0; j < e->nin; ++j) {
            if (!qcx_overlap(o[k], a[j])) continue;
            int inplace = PyArray_BYTES(o[k]) == PyArray_BYTES(a[j]) && lnd[j] == L &&
                          PyArray_IS_C_CONTIGUOUS(a[j]) &&
                          PyArray_NBYTES(a[j]) == PyArray_NBYTES(o[k]) && e->out_types[k] == 'd';
            for (int d = 0; inplace && d < L; ++d) inplace = PyArray_DIMS(a[j])[d] == lead[d];
            if (inplace) continue;
            PyArrayObject* c = (PyArrayObject*)PyArray_NewCopy(a[j], NPY_CORDER);
            if (!c) goto done;
            Py_DECREF(a[j]);
            a[j] = c;
        }
    }
    int32_t status = 0;
    size_t first_bad = 0, n_bad = 0;
    if (N > 0) {
        char *ip[QCX_MAX], *op[QCX_MAX];
        for (int k = 0; k < e->nin; ++k) ip[k] = PyArray_BYTES(a[k]);
        for (int k = 0; k < e->nout; ++k) op[k] = skip[k] ? NULL : PyArray_BYTES(o[k]);
        /* a C batch form when the inputs are whole batches or single elements */
        const qcx_variant* v = NULL;
        if (L > 0 && e->nvar) {
            unsigned mask = 0;
            int fits = 1;
            for (int k = 0; fits && k < e->nin; ++k) {
                /* leading axes all of length 1 (a (1, 4) against (n, 4)): one element */
                npy_intp cnt = 1;
                for (int d = 0; d < lnd[k]; ++d) cnt *= PyArray_DIMS(a[k])[d];
                if (lnd[k] == 0 || (cnt == 1 && N > 1)) continue;
                fits = lnd[k] == L && PyArray_IS_C_CONTIGUOUS(a[k]);
                for (int d = 0; fits && d < L; ++d) fits = PyArray_DIMS(a[k])[d] == lead[d];
                mask |= 1u << k;
            }
            /* a batch form writes its first nout outputs except the optional ones not
               wanted (NULL); the element function's others must be the ones not wanted */
            for (int i = 0; fits && i < e->nvar; ++i) {
                int outs_ok = 1;
                for (int k = 0; k < e->nout; ++k)
                    outs_ok &=
                        k >= e->var[i].nout ? skip[k] : !skip[k] || ((e->var[i].opt >> k) & 1u);
                if (e->var[i].mask == mask && outs_ok && qcx_fn[e->var[i].fid]) v = &e->var[i];
            }
        }
        if (v) {
            Py_BEGIN_ALLOW_THREADS status = v->call((size_t)N, ip, iv, op, &first_bad, &n_bad);
            Py_END_ALLOW_THREADS
        } else if (L == 0) {
            status = e->elem(ip, iv, op);
            n_bad = status != 0;
        } else {
            /* the element kernel over the leading axes: an odometer over lead, with stride 0 on a
               broadcast axis; outputs are C-contiguous */
            npy_intp st[QCX_MAX][NPY_MAXDIMS], osz[QCX_MAX];
            for (int k = 0; k < e->nin; ++k)
                for (int d = 0; d < L; ++d) {
                    int j = d - (L - lnd[k]);
                    st[k][d] = j < 0 || PyArray_DIMS(a[k])[j] == 1 ? 0 : PyArray_STRIDES(a[k])[j];
                }
            for (int k = 0; k < e->nout; ++k) {
                osz[k] = e->out_types[k] == 'd' ? 8 : e->out_types[k] == 'b' ? 1 : 4;
                for (int j = 0; j < e->out_nd[k]; ++j) osz[k] *= e->out_dims[k][j];
            }
            npy_intp idx[NPY_MAXDIMS] = {0};
            Py_BEGIN_ALLOW_THREADS for (npy_intp i = 0; i < N; ++i) {
                char *ep[QCX_MAX], *eo[QCX_MAX];
                for (int k = 0; k < e->nin; ++k) ep[k] = ip[k];
                for (int k = 0; k < e->nout; ++k) eo[k] = op[k] ? op[k] + i * osz[k] : NULL;
                int32_t s = e->elem(ep, iv, eo);
                if (s) {
                    if (!n_bad) {
                        status = s;
                        first_bad = (size_t)i;
                    }
                    ++n_bad;
                }
                for (int d = L - 1; d >= 0; --d) {
                    for (int k = 0; k < e->nin; ++k) ip[k] += st[k][d];
                    if (++idx[d] < lead[d]) break;
                    for (int k = 0; k < e->nin; ++k) ip[k] -= st[k][d] * lead[d];
                    idx[d] = 0;
                }
            }
            Py_END_ALLOW_THREADS
        }
    }
    if (status) {
        PyObject* r = L == 0 ? PyObject_CallFunction(qcx_fail_hook, "is", (int)status, e->name)
                             : PyObject_CallFunction(qcx_fail_hook, "isnn", (int)status, e->name,
                                                     (Py_ssize_t)first_bad, (Py_ssize_t)n_bad);
        Py_XDECREF(r);
        if (!PyErr_Occurred())
            PyErr_Format(PyExc_RuntimeError, "%s failed: %d", e->name, (int)status);
        goto done;
    }
    int nres = e->nout - nskip;
    if (nres == 0) {
        Py_INCREF(Py_None);
        result = Py_None;
    } else if (nres == 1) {
        int k = 0;
        while (skip[k]) ++k;
        result = qcx_value(e, k, L, given[k], o[k]);
    } else {
        result = PyTuple_New(nres);
        for (int k = 0, r = 0; result && k < e->nout; ++k) {
            if (skip[k]) continue;
            PyObject* x = qcx_value(e, k, L, given[k], o[k]);
            if (!x) {
                Py_CLEAR(result);
                break;
            }
            PyTuple_SET_ITEM(result, r++, x);
        }
    }
done:
    for (int k = 0; k < QCX_MAX; ++k) {
        Py_XDECREF(a[k]);
        Py_XDECREF(o[k]);
    }
    return result;
}

/* series(fid, inputs, outs, ints): a series function (qcx_series_table) over any leading axes.
   An input of n elements has shape (..., n) + element, a fixed one (...) + element; the leading
   axes broadcast (numpy's rules) and every series has the same n. Outputs of n elements get
   (lead..., n) + element, fixed ones (lead...) + element. The C function runs once per series,
   without the GIL. ints: the integers in C order (a handle as its address). An input sharing
   memory with an out= is copied first. A failure raises through the hook: with the C
   function's first_bad / n_bad for one series, else the first failing series (flat index over
   the leading axes) and the number of failing series; the other series' outputs are written. */
static PyObject* qcx_series(PyObject* self, PyObject* const* args, Py_ssize_t nargs) {
    (void)self;
    if (nargs != 4 || !PyTuple_Check(args[1]) || !PyTuple_Check(args[2]) ||
        !PyTuple_Check(args[3])) {
        PyErr_SetString(PyExc_TypeError, "series(fid, inputs, outs, ints)");
        return NULL;
    }
    long fid = PyLong_AsLong(args[0]);
    if (fid < 0 || fid >= QCX_NFUNCTIONS || !qcx_series_table[fid].call) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "series: not a series function");
        return NULL;
    }
    const qcx_sentry* e = &qcx_series_table[fid];
    if (!qcx_fn[fid]) {
        PyErr_Format(PyExc_NotImplementedError, "quatcalc: %s is not in the loaded library",
                     e->name);
        return NULL;
    }
    PyObject *ins = args[1], *outs = args[2], *ints = args[3];
    if (PyTuple_GET_SIZE(ins) != e->nin || PyTuple_GET_SIZE(outs) != e->nout ||
        PyTuple_GET_SIZE(ints) != e->nint) {
        PyErr_Format(PyExc_TypeError, "%s: %d inputs, %d outputs and %d integers expected", e->name,
                     e->nin, e->nout, e->nint);
        return NULL;
    }
    long iv[QCX_MAX] = {0};
    for (int j = 0; j < e->nint; ++j) {
        unsigned long long u = PyLong_AsUnsignedLongLongMask(PyTuple_GET_ITEM(ints, j));
        if (u == (unsigned long long)-1 && PyErr_Occurred()) return NULL;
        iv[j] = (long)u;
    }
    PyArrayObject *a[QCX_MAX] = {0}, *o[QCX_MAX] = {0};
    int given[QCX_MAX] = {0}, lnd[QCX_MAX] = {0};
    PyObject* result = NULL;
    int L = 0;
    npy_intp n = -1, lead[NPY_MAXDIMS];
    for (int k = 0; k < e->nin; ++k) {
        int isn = e->in_n[k] == '1';
        PyArrayObject* x = qcx_input(PyTuple_GET_ITEM(ins, k), e->name, e->in_names[k], e->in_nd[k],
                                     e->in_dims[k], isn);
        if (!x) goto done;
        /* whole series are read as blocks: C order */
        a[k] = (PyArrayObject*)PyArray_GETCONTIGUOUS(x);
        Py_DECREF(x);
        if (!a[k]) goto done;
        lnd[k] = PyArray_NDIM(a[k]) - e->in_nd[k] - isn;
        if (isn) {
            npy_intp m = PyArray_DIMS(a[k])[lnd[k]];
            if (n >= 0 && m != n) {
                PyErr_Format(PyExc_ValueError, "%s: argument %s has %zd elements, the others %zd",
                             e->name, e->in_names[k], (Py_ssize_t)m, (Py_ssize_t)n);
                goto done;
            }
            n = m;
        }
        if (lnd[k] > L) L = lnd[k];
    }
    if (L > NPY_MAXDIMS - 4) {
        PyErr_Format(PyExc_ValueError, "%s: too many leading axes", e->name);
        goto done;
    }
    if (qcx_broadcast(e->name, e->in_names, a, lnd, e->nin, L, lead)) goto done;
    npy_intp S = 1;
    for (int j = 0; j < L; ++j) S *= lead[j];
    for (int k = 0; k < e->nout; ++k) {
        PyObject* ob = PyTuple_GET_ITEM(outs, k);
        char t = e->out_types[k];
        int isn = e->out_n[k] == '1';
        int nd = L + isn + e->out_nd[k];
        npy_intp dims[NPY_MAXDIMS];
        memcpy(dims, lead, (size_t)L * sizeof(npy_intp));
        if (isn) dims[L] = n;
        for (int j = 0; j < e->out_nd[k]; ++j) dims[L + isn + j] = e->out_dims[k][j];
        if (ob == Py_False) {
            if (e->out_opt[k] != '1') {
                PyErr_Format(PyExc_TypeError, "%s: %s=False: this output is not optional", e->name,
                             e->out_names[k]);
                goto done;
            }
            continue;
        }
        o[k] = qcx_out(e->name, e->out_names, k, ob, t, nd, dims, e->out_nd[k] == 2, o, given);
        if (!o[k]) goto done;
        given[k] = ob != Py_None;
    }
    for (int k = 0; k < e->nout; ++k) {
        if (!given[k]) continue;
        for (int j = 0; j < e->nin; ++j) {
            if (!qcx_overlap(o[k], a[j])) continue;
            PyArrayObject* c = (PyArrayObject*)PyArray_NewCopy(a[j], NPY_CORDER);
            if (!c) goto done;
            Py_DECREF(a[j]);
            a[j] = c;
        }
    }
    int32_t status = 0;
    size_t first_bad = 0, n_bad = 0;
    if (S > 0) {
        /* per input, the byte stride of each leading axis (0 where it broadcasts); outputs
           advance by one series' block */
        npy_intp st[QCX_MAX][NPY_MAXDIMS], ob[QCX_MAX];
        char *ip[QCX_MAX], *op[QCX_MAX];
        for (int k = 0; k < e->nin; ++k) {
            ip[k] = PyArray_BYTES(a[k]);
            for (int d = 0; d < L; ++d) {
                int j = d - (L - lnd[k]);
                st[k][d] = j < 0 || PyArray_DIMS(a[k])[j] == 1 ? 0 : PyArray_STRIDES(a[k])[j];
            }
        }
        for (int k = 0; k < e->nout; ++k) {
            op[k] = o[k] ? PyArray_BYTES(o[k]) : NULL;
            ob[k] = o[k] && S ? PyArray_NBYTES(o[k]) / S : 0;
        }
        npy_intp idx[NPY_MAXDIMS] = {0};
        Py_BEGIN_ALLOW_THREADS for (npy_intp i = 0; i < S; ++i) {
            char* eo[QCX_MAX];
            for (int k = 0; k < e->nout; ++k) eo[k] = op[k] ? op[k] + i * ob[k] : NULL;
            size_t fb = 0, nb = 0;
            int32_t s = e->call((size_t)n, ip, iv, eo, &fb, &nb);
            if (s) {
                if (!status) {
                    status = s;
                    first_bad = L ? (size_t)i : fb;
                    n_bad = L ? 0 : nb;
                }
                if (L) ++n_bad;
            }
            for (int d = L - 1; d >= 0; --d) {
                for (int k = 0; k < e->nin; ++k) ip[k] += st[k][d];
                if (++idx[d] < lead[d]) break;
                for (int k = 0; k < e->nin; ++k) ip[k] -= st[k][d] * lead[d];
                idx[d] = 0;
            }
        }
        Py_END_ALLOW_THREADS
    }
    if (status) {
        PyObject* r = L == 0 && !e->report
                          ? PyObject_CallFunction(qcx_fail_hook, "is", (int)status, e->name)
                          : PyObject_CallFunction(qcx_fail_hook, "isnn", (int)status, e->name,
                                                  (Py_ssize_t)first_bad, (Py_ssize_t)n_bad);
        Py_XDECREF(r);
        if (!PyErr_Occurred())
            PyErr_Format(PyExc_RuntimeError, "%s failed: %d", e->name, (int)status);
        goto done;
    }
    int nres = 0;
    for (int k = 0; k < e->nout; ++k) nres += o[k] != NULL;
    result = nres == 1 ? NULL : PyTuple_New(nres);
    if (nres > 1 && !result) goto done;
    for (int k = 0, r = 0; k < e->nout; ++k) {
        if (!o[k]) continue;
        PyObject* x;
        if (PyArray_NDIM(o[k]) == 0 && !given[k])
            x = e->out_types[k] == 'd' ? PyFloat_FromDouble(*(double*)PyArray_DATA(o[k]))
                                       : PyLong_FromLong(*(int32_t*)PyArray_DATA(o[k]));
        else {
            Py_INCREF(o[k]);
            x = (PyObject*)o[k];
        }
        if (!x) {
            Py_CLEAR(result);
            goto done;
        }
        if (nres == 1) {
            result = x;
            break;
        }
        PyTuple_SET_ITEM(result, r++, x);
    }
done:
    for (int k = 0; k < QCX_MAX; ++k) {
        Py_XDECREF(a[k]);
        Py_XDECREF(o[k]);
    }
    return result;
}

/* reorder(quat, scalar_last, fid): quaternions (..., 4) as a new C-contiguous float64 array in
   the other component order: scalar_last true reads (x, y, z, w) and writes (w, x, y, z), false
   the reverse. fid >= 0: the element-wise function of that index (one (4,) input, one (4,)
   output, a batch form over whole arrays: qc_normalize) then runs on the result in place, block
   by block while the block is in cache, so converting and normalizing is one pass over the
   memory (a numpy column permutation is a pass of its own, as long as the C call). A failure
   raises through the hook with the first failing element (flat index) and the count. */
/* elements per fused block: 4 KB of quaternions stay in L1 between the two steps */
#define QCX_BLOCK 128
static PyObject* qcx_reorder(PyObject* self, PyObject* const* args, Py_ssize_t nargs) {
    (void)self;
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "reorder(quat, scalar_last, fid)");
        return NULL;
    }
    int last = PyObject_IsTrue(args[1]);
    long fid = PyLong_AsLong(args[2]);
    if (last < 0 || (fid == -1 && PyErr_Occurred())) return NULL;
    const qcx_variant* v = NULL;
    const char* name = "reorder";
    if (fid >= 0) {
        const qcx_entry* e = fid < QCX_NFUNCTIONS ? &qcx_table[fid] : NULL;
        if (!e || !e->elem || e->nin != 1 || e->nout != 1 || e->nint || e->in_nd[0] != 1 ||
            e->in_dims[0][0] != 4 || e->out_nd[0] != 1 || e->out_dims[0][0] != 4) {
            PyErr_SetString(PyExc_ValueError, "reorder: not a quaternion -> quaternion function");
            return NULL;
        }
        for (int i = 0; i < e->nvar; ++i)
            if (e->var[i].mask == 1u && e->var[i].nout == 1 && qcx_fn[e->var[i].fid])
                v = &e->var[i];
        if (!v) {
            PyErr_Format(PyExc_NotImplementedError, "quatcalc: %s's batch form is not loaded",
                         e->name);
            return NULL;
        }
        name = e->name;
    }
    static const npy_intp four[1] = {4};
    PyArrayObject* x = qcx_input(args[0], name, "quat", 1, four, 0);
    if (!x) return NULL;
    PyArrayObject* a = (PyArrayObject*)PyArray_GETCONTIGUOUS(x);
    Py_DECREF(x);
    if (!a) return NULL;
    PyArrayObject* o =
        (PyArrayObject*)PyArray_SimpleNew(PyArray_NDIM(a), PyArray_DIMS(a), NPY_DOUBLE);
    if (!o) {
        Py_DECREF(a);
        return NULL;
    }
    const size_t n = (size_t)(PyArray_SIZE(a) / 4);
    const double* in = (const double*)PyArray_DATA(a);
    double* out = (double*)PyArray_DATA(o);
    /* the component written at j is read at src[j] */
    const int src[4] = {last ? 3 : 1, last ? 0 : 2, last ? 1 : 3, last ? 2 : 0};
    int32_t status = 0;
    size_t first_bad = 0, n_bad = 0;
    Py_BEGIN_ALLOW_THREADS for (size_t b = 0; b < n; b += QCX_BLOCK) {
        const size_t m = n - b < QCX_BLOCK ? n - b : QCX_BLOCK;
        const double* s = in + 4 * b;
        double* d = out + 4 * b;
        for (size_t i = 0; i < m; ++i) {
            d[4 * i] = s[4 * i + src[0]];
            d[4 * i + 1] = s[4 * i + src[1]];
            d[4 * i + 2] = s[4 * i + src[2]];
            d[4 * i + 3] = s[4 * i + src[3]];
        }
        if (v) {
            char* ip[1] = {(char*)d};
            char* op[1] = {(char*)d};
            size_t fb = 0, nb = 0;
            int32_t st = v->call(m, ip, NULL, op, &fb, &nb);
            if (st && !n_bad) {
                status = st;
                first_bad = b + fb;
            }
            n_bad += st ? nb : 0;
        }
    }
    Py_END_ALLOW_THREADS Py_DECREF(a);
    if (status) {
        PyObject* r = PyObject_CallFunction(qcx_fail_hook, "isnn", (int)status, name,
                                            (Py_ssize_t)first_bad, (Py_ssize_t)n_bad);
        Py_XDECREF(r);
        if (!PyErr_Occurred()) PyErr_Format(PyExc_RuntimeError, "%s failed: %d", name, (int)status);
        Py_DECREF(o);
        return NULL;
    }
    return (PyObject*)o;
}

/* The number of doubles of one element of a (nd, dims) argument. */
static npy_intp qcx_elem_size(int nd, const npy_intp* dims) {
    npy_intp m = 1;
    for (int j = 0; j < nd; ++j) m *= dims[j];
    return m;
}

/* row_norms(fid, inputs): the Euclidean norm of each row of the element-wise function fid's one
   vector output (|Log q| is the rotation angle, |q (-) p| the angle between two rotations),
   without the (n, 3) array: the batch form runs block by block into a buffer in cache. Each
   input is (m, ...element) with m = n or 1 (a length-1 stack pairs with all n: copied once
   into a block of n-element layout, so the batch form taking every input as n elements runs);
   the result is (n,) float64. A failure raises through the hook with the first failing
   element and the count. */
static PyObject* qcx_row_norms(PyObject* self, PyObject* const* args, Py_ssize_t nargs) {
    (void)self;
    if (nargs != 2 || !PyTuple_Check(args[1])) {
        PyErr_SetString(PyExc_TypeError, "row_norms(fid, inputs)");
        return NULL;
    }
    long fid = PyLong_AsLong(args[0]);
    const qcx_entry* e = fid >= 0 && fid < QCX_NFUNCTIONS ? &qcx_table[fid] : NULL;
    if (!e || !e->elem || e->nout != 1 || e->nint || e->out_nd[0] != 1 || e->out_dims[0][0] > 4 ||
        e->out_types[0] != 'd') {
        if (!PyErr_Occurred())
            PyErr_SetString(PyExc_ValueError, "row_norms: not a function with one vector output");
        return NULL;
    }
    if (!qcx_fn[fid]) {
        PyErr_Format(PyExc_NotImplementedError, "quatcalc: %s is not in the loaded library",
                     e->name);
        return NULL;
    }
    if (PyTuple_GET_SIZE(args[1]) != e->nin) {
        PyErr_Format(PyExc_TypeError, "%s: %d inputs expected", e->name, e->nin);
        return NULL;
    }
    PyArrayObject* a[QCX_MAX] = {0};
    double* rep[QCX_MAX] = {0}; /* a length-1 input repeated over one block */
    PyObject* result = NULL;
    npy_intp n = 1, m[QCX_MAX], esz[QCX_MAX];
    for (int k = 0; k < e->nin; ++k) {
        PyArrayObject* x = qcx_input(PyTuple_GET_ITEM(args[1], k), e->name, e->in_names[k],
                                     e->in_nd[k], e->in_dims[k], 1);
        if (!x) goto done;
        a[k] = (PyArrayObject*)PyArray_GETCONTIGUOUS(x);
        Py_DECREF(x);
        if (!a[k]) goto done;
        if (PyArray_NDIM(a[k]) != e->in_nd[k] + 1) {
            PyErr_Format(PyExc_ValueError, "%s: argument %s must be a stack (n, ...element)",
                         e->name, e->in_names[k]);
            goto done;
        }
        m[k] = PyArray_DIMS(a[k])[0];
        esz[k] = qcx_elem_size(e->in_nd[k], e->in_dims[k]);
        if (m[k] != 1) {
            if (n != 1 && m[k] != n) {
                PyErr_Format(PyExc_ValueError,
                             "%s: argument %s has %zd elements, expected %zd "
                             "or 1",
                             e->name, e->in_names[k], (Py_ssize_t)m[k], (Py_ssize_t)n);
                goto done;
            }
            n = m[k];
        }
    }
    const qcx_variant* v = NULL;
    for (int i = 0; i < e->nvar; ++i)
        if (e->var[i].mask == (1u << e->nin) - 1u && e->var[i].nout == 1 && qcx_fn[e->var[i].fid])
            v = &e->var[i];
    for (int k = 0; v && k < e->nin; ++k) {
        if (m[k] == n) continue;
        rep[k] = (double*)PyMem_RawMalloc((size_t)(QCX_BLOCK * esz[k]) * sizeof(double));
        if (!rep[k]) {
            PyErr_NoMemory();
            goto done;
        }
        for (npy_intp i = 0; i < QCX_BLOCK; ++i)
            memcpy(rep[k] + i * esz[k], PyArray_DATA(a[k]), (size_t)esz[k] * sizeof(double));
    }
    result = PyArray_SimpleNew(1, &n, NPY_DOUBLE);
    if (!result) goto done;
    const npy_intp w = e->out_dims[0][0];
    double* res = (double*)PyArray_DATA((PyArrayObject*)result);
    int32_t status = 0;
    size_t first_bad = 0, n_bad = 0;
    Py_BEGIN_ALLOW_THREADS double buf[QCX_BLOCK * 4];
    for (npy_intp b = 0; b < n; b += QCX_BLOCK) {
        const npy_intp cnt = n - b < QCX_BLOCK ? n - b : QCX_BLOCK;
        char *ip[QCX_MAX], *op[1] = {(char*)buf};
        for (int k = 0; k < e->nin; ++k)
            ip[k] = rep[k] ? (char*)rep[k]
                           : PyArray_BYTES(a[k]) +
                                 (m[k] == n ? b * esz[k] * (npy_intp)sizeof(double) : 0);
        size_t fb = 0, nb = 0;
        int32_t st = 0;
        if (v) {
            st = v->call((size_t)cnt, ip, NULL, op, &fb, &nb);
        } else { /* no batch form: the element kernel */
            for (npy_intp i = 0; i < cnt; ++i) {
                char *ep[QCX_MAX], *eo[1] = {(char*)(buf + i * w)};
                for (int k = 0; k < e->nin; ++k)
                    ep[k] = ip[k] + (m[k] == n ? i * esz[k] * (npy_intp)sizeof(double) : 0);
                int32_t s1 = e->elem(ep, NULL, eo);
                if (s1 && !nb++) {
                    st = s1;
                    fb = (size_t)i;
                }
            }
        }
        if (st && !n_bad) {
            status = st;
            first_bad = (size_t)b + fb;
        }
        n_bad += st ? nb : 0;
        double* r = res + b;
        if (w == 3) { /* the rotation vectors: a loop the compiler vectorizes */
            for (npy_intp i = 0; i < cnt; ++i)
                r[i] = buf[3 * i] * buf[3 * i] + buf[3 * i + 1] * buf[3 * i + 1] +
                       buf[3 * i + 2] * buf[3 * i + 2];
        } else {
            for (npy_intp i = 0; i < cnt; ++i) {
                double sq = 0.0;
                for (npy_intp j = 0; j < w; ++j) sq += buf[i * w + j] * buf[i * w + j];
                r[i] = sq;
            }
        }
        for (npy_intp i = 0; i < cnt; ++i) r[i] = sqrt(r[i]);
    }
    Py_END_ALLOW_THREADS if (status) {
        PyObject* r = PyObject_CallFunction(qcx_fail_hook, "isnn", (int)status, e->name,
                                            (Py_ssize_t)first_bad, (Py_ssize_t)n_bad);
        Py_XDECREF(r);
        if (!PyErr_Occurred())
            PyErr_Format(PyExc_RuntimeError, "%s failed: %d", e->name, (int)status);
        Py_CLEAR(result);
    }
done:
    for (int k = 0; k < QCX_MAX; ++k) {
        Py_XDECREF(a[k]);
        if (rep[k]) PyMem_RawFree(rep[k]);
    }
    return result;
}

static PyObject* qcx_bind(PyObject* self, PyObject* arg) {
    (void)self;
    if (!PyTuple_Check(arg) || PyTuple_GET_SIZE(arg) != QCX_NFUNCTIONS) {
        PyErr_Format(PyExc_ValueError, "bind: a tuple of %d addresses", QCX_NFUNCTIONS);
        return NULL;
    }
    for (int i = 0; i < QCX_NFUNCTIONS; ++i) {
        PyObject* x = PyTuple_GET_ITEM(arg, i);
        qcx_fn[i] = x == Py_None ? NULL : PyLong_AsVoidPtr(x);
        if (PyErr_Occurred()) return NULL;
    }
    Py_RETURN_NONE;
}

static PyObject* qcx_set_fail(PyObject* self, PyObject* fn) {
    (void)self;
    Py_XDECREF(qcx_fail_hook);
    Py_INCREF(fn);
    qcx_fail_hook = fn;
    Py_RETURN_NONE;
}

static PyObject* qcx_elementwise(PyObject* self, PyObject* noargs) {
    (void)self;
    (void)noargs;
    PyObject* r = PyList_New(0);
    for (int i = 0; r && i < QCX_NFUNCTIONS; ++i)
        if (qcx_table[i].elem || qcx_series_table[i].call) {
            PyObject* s = PyUnicode_FromString(qcx_table[i].elem ? qcx_table[i].name
                                                                 : qcx_series_table[i].name);
            PyList_Append(r, s);
            Py_XDECREF(s);
        }
    return r;
}

static PyMethodDef qcx_methods[] = {
    {"apply", (PyCFunction)(void (*)(void))qcx_apply, METH_FASTCALL,
     "apply(fid, inputs, outs[, ints]): one element-wise call with numpy semantics."},
    {"series", (PyCFunction)(void (*)(void))qcx_series, METH_FASTCALL,
     "series(fid, inputs, outs, ints): a series function over any leading axes."},
    {"reorder", (PyCFunction)(void (*)(void))qcx_reorder, METH_FASTCALL,
     "reorder(quat, scalar_last, fid): (..., 4) quaternions in the other component order, "
     "then the function fid (-1: none) in place."},
    {"row_norms", (PyCFunction)(void (*)(void))qcx_row_norms, METH_FASTCALL,
     "row_norms(fid, inputs): the norm of each row of fid's vector output, blockwise."},
    {"bind", qcx_bind, METH_O, "bind(addresses): the C functions' addresses, by function index."},
    {"set_fail", qcx_set_fail, METH_O, "set_fail(fn): fn(status, name[, index, count]) raises."},
    {"elementwise", qcx_elementwise, METH_NOARGS,
     "The C names of the element-wise and series functions."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef qcx_module = {PyModuleDef_HEAD_INIT,
                                        "_ext",
                                        "quatcalc's element-wise calls in C (see _ext.c).",
                                        -1,
                                        qcx_methods,
                                        NULL,
                                        NULL,
                                        NULL,
                                        NULL};

PyMODINIT_FUNC PyInit__ext(void) {
    import_array();
    return PyModule_Create(&qcx_module);
}
