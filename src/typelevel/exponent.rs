//! Integer exponents of base dimensions, as typenum integers.
//!
//! typenum's own arithmetic (`Add`, `Neg`, …) is defined by conditional impls, so generic code
//! that adds two exponents must carry an `A: Add<B>` bound. That is what makes units libraries
//! unpleasant to write generic code with. Here each exponent from −32 to 32 gets its sums and
//! products as *generic associated types* computed from a successor/predecessor table: in
//! generic code `E::Add<F>` is always a valid exponent and needs no bound at all.
//!
//! Beyond ±32 the table saturates into [`Overflow`], whose value is a compile-time error when
//! it is ever printed or converted.

use typenum::consts::*;

/// An integer exponent of a base dimension: one of typenum's `N32 … Z0 … P32`.
///
/// Every operation is an associated type, so it needs no `where` clause in generic code.
pub trait Exponent: 'static + Sealed {
    /// The exponent as a number.
    const VALUE: i8;
    /// `self + 1`.
    type Succ: Exponent;
    /// `self − 1`.
    type Pred: Exponent;
    /// `−self`.
    type Neg: Exponent<Neg = Self>;
    /// `self + R`.
    type Add<R: Exponent>: Exponent;
    /// `self × R`.
    type Times<R: Exponent>: Exponent;
    /// `self / 2` for an even exponent; [`Overflow`] for an odd one, which the [`Even`] gate
    /// keeps from ever being used.
    type Half: Exponent;
}

/// An even exponent, whose half is again an exponent (needed for `sqrt`).
#[diagnostic::on_unimplemented(
    message = "`sqrt` needs a quantity whose dimension has only even exponents, and this one has an odd exponent",
    label = "this dimension has an odd exponent",
    note = "the square root of an odd power of a unit (e.g. √m) is not a physical dimension"
)]
pub trait Even: Exponent {}

/// An exponent outside −32…32: a dimension no physical computation reaches.
pub enum Overflow {}

mod sealed {
    pub trait Sealed {}
}
pub(crate) use sealed::Sealed;

impl Sealed for Overflow {}
impl Exponent for Overflow {
    const VALUE: i8 = panic!("kinestat: a dimension exponent left the range -32..=32");
    type Succ = Overflow;
    type Pred = Overflow;
    type Neg = Overflow;
    type Add<R: Exponent> = Overflow;
    type Times<R: Exponent> = Overflow;
    type Half = Overflow;
}

macro_rules! exponent {
    ($e:ident, succ $s:ident, pred $p:ident, neg $n:ident, add $add:ty, times $times:ty, half $h:ident) => {
        impl Sealed for $e {}
        impl Exponent for $e {
            const VALUE: i8 = <$e as typenum::Integer>::I8;
            type Succ = $s;
            type Pred = $p;
            type Neg = $n;
            type Add<R: Exponent> = $add;
            type Times<R: Exponent> = $times;
            type Half = $h;
        }
    };
}

macro_rules! even {
    ($e:ident) => {
        #[diagnostic::do_not_recommend]
        impl Even for $e {}
    };
}

exponent!(N32, succ N31, pred Overflow, neg P32, add <N31 as Exponent>::Add<R::Pred>, times <<N31 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N16);
exponent!(N31, succ N30, pred N32, neg P31, add <N30 as Exponent>::Add<R::Pred>, times <<N30 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N30, succ N29, pred N31, neg P30, add <N29 as Exponent>::Add<R::Pred>, times <<N29 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N15);
exponent!(N29, succ N28, pred N30, neg P29, add <N28 as Exponent>::Add<R::Pred>, times <<N28 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N28, succ N27, pred N29, neg P28, add <N27 as Exponent>::Add<R::Pred>, times <<N27 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N14);
exponent!(N27, succ N26, pred N28, neg P27, add <N26 as Exponent>::Add<R::Pred>, times <<N26 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N26, succ N25, pred N27, neg P26, add <N25 as Exponent>::Add<R::Pred>, times <<N25 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N13);
exponent!(N25, succ N24, pred N26, neg P25, add <N24 as Exponent>::Add<R::Pred>, times <<N24 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N24, succ N23, pred N25, neg P24, add <N23 as Exponent>::Add<R::Pred>, times <<N23 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N12);
exponent!(N23, succ N22, pred N24, neg P23, add <N22 as Exponent>::Add<R::Pred>, times <<N22 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N22, succ N21, pred N23, neg P22, add <N21 as Exponent>::Add<R::Pred>, times <<N21 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N11);
exponent!(N21, succ N20, pred N22, neg P21, add <N20 as Exponent>::Add<R::Pred>, times <<N20 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N20, succ N19, pred N21, neg P20, add <N19 as Exponent>::Add<R::Pred>, times <<N19 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N10);
exponent!(N19, succ N18, pred N20, neg P19, add <N18 as Exponent>::Add<R::Pred>, times <<N18 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N18, succ N17, pred N19, neg P18, add <N17 as Exponent>::Add<R::Pred>, times <<N17 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N9);
exponent!(N17, succ N16, pred N18, neg P17, add <N16 as Exponent>::Add<R::Pred>, times <<N16 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N16, succ N15, pred N17, neg P16, add <N15 as Exponent>::Add<R::Pred>, times <<N15 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N8);
exponent!(N15, succ N14, pred N16, neg P15, add <N14 as Exponent>::Add<R::Pred>, times <<N14 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N14, succ N13, pred N15, neg P14, add <N13 as Exponent>::Add<R::Pred>, times <<N13 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N7);
exponent!(N13, succ N12, pred N14, neg P13, add <N12 as Exponent>::Add<R::Pred>, times <<N12 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N12, succ N11, pred N13, neg P12, add <N11 as Exponent>::Add<R::Pred>, times <<N11 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N6);
exponent!(N11, succ N10, pred N12, neg P11, add <N10 as Exponent>::Add<R::Pred>, times <<N10 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N10, succ N9, pred N11, neg P10, add <N9 as Exponent>::Add<R::Pred>, times <<N9 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N5);
exponent!(N9, succ N8, pred N10, neg P9, add <N8 as Exponent>::Add<R::Pred>, times <<N8 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N8, succ N7, pred N9, neg P8, add <N7 as Exponent>::Add<R::Pred>, times <<N7 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N4);
exponent!(N7, succ N6, pred N8, neg P7, add <N6 as Exponent>::Add<R::Pred>, times <<N6 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N6, succ N5, pred N7, neg P6, add <N5 as Exponent>::Add<R::Pred>, times <<N5 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N3);
exponent!(N5, succ N4, pred N6, neg P5, add <N4 as Exponent>::Add<R::Pred>, times <<N4 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N4, succ N3, pred N5, neg P4, add <N3 as Exponent>::Add<R::Pred>, times <<N3 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N2);
exponent!(N3, succ N2, pred N4, neg P3, add <N2 as Exponent>::Add<R::Pred>, times <<N2 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(N2, succ N1, pred N3, neg P2, add <N1 as Exponent>::Add<R::Pred>, times <<N1 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N1);
exponent!(N1, succ Z0, pred N2, neg P1, add <Z0 as Exponent>::Add<R::Pred>, times <<Z0 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow);
exponent!(Z0, succ P1, pred N1, neg Z0, add R, times Z0, half Z0);
exponent!(P1, succ P2, pred Z0, neg N1, add <Z0 as Exponent>::Add<R::Succ>, times <<Z0 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P2, succ P3, pred P1, neg N2, add <P1 as Exponent>::Add<R::Succ>, times <<P1 as Exponent>::Times<R> as Exponent>::Add<R>, half P1);
exponent!(P3, succ P4, pred P2, neg N3, add <P2 as Exponent>::Add<R::Succ>, times <<P2 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P4, succ P5, pred P3, neg N4, add <P3 as Exponent>::Add<R::Succ>, times <<P3 as Exponent>::Times<R> as Exponent>::Add<R>, half P2);
exponent!(P5, succ P6, pred P4, neg N5, add <P4 as Exponent>::Add<R::Succ>, times <<P4 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P6, succ P7, pred P5, neg N6, add <P5 as Exponent>::Add<R::Succ>, times <<P5 as Exponent>::Times<R> as Exponent>::Add<R>, half P3);
exponent!(P7, succ P8, pred P6, neg N7, add <P6 as Exponent>::Add<R::Succ>, times <<P6 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P8, succ P9, pred P7, neg N8, add <P7 as Exponent>::Add<R::Succ>, times <<P7 as Exponent>::Times<R> as Exponent>::Add<R>, half P4);
exponent!(P9, succ P10, pred P8, neg N9, add <P8 as Exponent>::Add<R::Succ>, times <<P8 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P10, succ P11, pred P9, neg N10, add <P9 as Exponent>::Add<R::Succ>, times <<P9 as Exponent>::Times<R> as Exponent>::Add<R>, half P5);
exponent!(P11, succ P12, pred P10, neg N11, add <P10 as Exponent>::Add<R::Succ>, times <<P10 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P12, succ P13, pred P11, neg N12, add <P11 as Exponent>::Add<R::Succ>, times <<P11 as Exponent>::Times<R> as Exponent>::Add<R>, half P6);
exponent!(P13, succ P14, pred P12, neg N13, add <P12 as Exponent>::Add<R::Succ>, times <<P12 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P14, succ P15, pred P13, neg N14, add <P13 as Exponent>::Add<R::Succ>, times <<P13 as Exponent>::Times<R> as Exponent>::Add<R>, half P7);
exponent!(P15, succ P16, pred P14, neg N15, add <P14 as Exponent>::Add<R::Succ>, times <<P14 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P16, succ P17, pred P15, neg N16, add <P15 as Exponent>::Add<R::Succ>, times <<P15 as Exponent>::Times<R> as Exponent>::Add<R>, half P8);
exponent!(P17, succ P18, pred P16, neg N17, add <P16 as Exponent>::Add<R::Succ>, times <<P16 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P18, succ P19, pred P17, neg N18, add <P17 as Exponent>::Add<R::Succ>, times <<P17 as Exponent>::Times<R> as Exponent>::Add<R>, half P9);
exponent!(P19, succ P20, pred P18, neg N19, add <P18 as Exponent>::Add<R::Succ>, times <<P18 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P20, succ P21, pred P19, neg N20, add <P19 as Exponent>::Add<R::Succ>, times <<P19 as Exponent>::Times<R> as Exponent>::Add<R>, half P10);
exponent!(P21, succ P22, pred P20, neg N21, add <P20 as Exponent>::Add<R::Succ>, times <<P20 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P22, succ P23, pred P21, neg N22, add <P21 as Exponent>::Add<R::Succ>, times <<P21 as Exponent>::Times<R> as Exponent>::Add<R>, half P11);
exponent!(P23, succ P24, pred P22, neg N23, add <P22 as Exponent>::Add<R::Succ>, times <<P22 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P24, succ P25, pred P23, neg N24, add <P23 as Exponent>::Add<R::Succ>, times <<P23 as Exponent>::Times<R> as Exponent>::Add<R>, half P12);
exponent!(P25, succ P26, pred P24, neg N25, add <P24 as Exponent>::Add<R::Succ>, times <<P24 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P26, succ P27, pred P25, neg N26, add <P25 as Exponent>::Add<R::Succ>, times <<P25 as Exponent>::Times<R> as Exponent>::Add<R>, half P13);
exponent!(P27, succ P28, pred P26, neg N27, add <P26 as Exponent>::Add<R::Succ>, times <<P26 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P28, succ P29, pred P27, neg N28, add <P27 as Exponent>::Add<R::Succ>, times <<P27 as Exponent>::Times<R> as Exponent>::Add<R>, half P14);
exponent!(P29, succ P30, pred P28, neg N29, add <P28 as Exponent>::Add<R::Succ>, times <<P28 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P30, succ P31, pred P29, neg N30, add <P29 as Exponent>::Add<R::Succ>, times <<P29 as Exponent>::Times<R> as Exponent>::Add<R>, half P15);
exponent!(P31, succ P32, pred P30, neg N31, add <P30 as Exponent>::Add<R::Succ>, times <<P30 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow);
exponent!(P32, succ Overflow, pred P31, neg N32, add <P31 as Exponent>::Add<R::Succ>, times <<P31 as Exponent>::Times<R> as Exponent>::Add<R>, half P16);

even!(N32);
even!(N30);
even!(N28);
even!(N26);
even!(N24);
even!(N22);
even!(N20);
even!(N18);
even!(N16);
even!(N14);
even!(N12);
even!(N10);
even!(N8);
even!(N6);
even!(N4);
even!(N2);
even!(Z0);
even!(P2);
even!(P4);
even!(P6);
even!(P8);
even!(P10);
even!(P12);
even!(P14);
even!(P16);
even!(P18);
even!(P20);
even!(P22);
even!(P24);
even!(P26);
even!(P28);
even!(P30);
even!(P32);
