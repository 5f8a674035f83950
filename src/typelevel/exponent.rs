//! Integer exponents of base dimensions: kinestat's own markers `N32 … Z … P32`.
//!
//! typenum's own arithmetic (`Add`, `Neg`, …) is defined by conditional impls, so generic code
//! that adds two exponents must carry an `A: Add<B>` bound. That is what makes units libraries
//! unpleasant to write generic code with. Here each exponent from −32 to 32 gets its sums and
//! products as *generic associated types* computed from a successor/predecessor table: in
//! generic code `E::Add<F>` is always a valid exponent and needs no bound at all.
//!
//! Beyond ±32 the table saturates into [`Overflow`], whose value is a compile-time error when
//! it is ever printed or converted.

// Markers of kinestat's own rather than typenum's integers: the exponents are part of every
// dimension a compile error prints, and typenum's `P1` prints as `PInt<UInt<UTerm, B1>>`.
use super::dim::{Cont, Table};
use super::logic::{Bool, False, True};

macro_rules! markers {
    ($($e:ident = $v:literal),* $(,)?) => {
        $(
            #[doc = concat!("The exponent ", stringify!($v), ".")]
            pub enum $e {}
        )*
    };
}

/// An integer exponent of a base dimension: one of `N32 … Z … P32`.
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
    /// The entry for this exponent in a node of the name trie
    /// ([`Table`]).
    type Pick<Tb: Table>: Cont;
    /// Whether the exponent is zero.
    type IsZero: Bool;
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

markers!(
    N32 = -32,
    N31 = -31,
    N30 = -30,
    N29 = -29,
    N28 = -28,
    N27 = -27,
    N26 = -26,
    N25 = -25,
    N24 = -24,
    N23 = -23,
    N22 = -22,
    N21 = -21,
    N20 = -20,
    N19 = -19,
    N18 = -18,
    N17 = -17,
    N16 = -16,
    N15 = -15,
    N14 = -14,
    N13 = -13,
    N12 = -12,
    N11 = -11,
    N10 = -10,
    N9 = -9,
    N8 = -8,
    N7 = -7,
    N6 = -6,
    N5 = -5,
    N4 = -4,
    N3 = -3,
    N2 = -2,
    N1 = -1,
    Z = 0,
    P1 = 1,
    P2 = 2,
    P3 = 3,
    P4 = 4,
    P5 = 5,
    P6 = 6,
    P7 = 7,
    P8 = 8,
    P9 = 9,
    P10 = 10,
    P11 = 11,
    P12 = 12,
    P13 = 13,
    P14 = 14,
    P15 = 15,
    P16 = 16,
    P17 = 17,
    P18 = 18,
    P19 = 19,
    P20 = 20,
    P21 = 21,
    P22 = 22,
    P23 = 23,
    P24 = 24,
    P25 = 25,
    P26 = 26,
    P27 = 27,
    P28 = 28,
    P29 = 29,
    P30 = 30,
    P31 = 31,
    P32 = 32,
);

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
    type Pick<Tb: Table> = Tb::Else;
    type IsZero = False;
}

macro_rules! exponent {
    ($e:ident = $v:literal, succ $s:ident, pred $p:ident, neg $n:ident, add $add:ty, times $times:ty, half $h:ident, pick $pick:ident, zero $zero:ident) => {
        impl Sealed for $e {}
        impl Exponent for $e {
            const VALUE: i8 = $v;
            type Succ = $s;
            type Pred = $p;
            type Neg = $n;
            type Add<R: Exponent> = $add;
            type Times<R: Exponent> = $times;
            type Half = $h;
            type Pick<Tb: Table> = Tb::$pick;
            type IsZero = $zero;
        }
    };
}

macro_rules! even {
    ($e:ident) => {
        #[diagnostic::do_not_recommend]
        impl Even for $e {}
    };
}

exponent!(N32 = -32, succ N31, pred Overflow, neg P32, add <N31 as Exponent>::Add<R::Pred>, times <<N31 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N16, pick Else, zero False);
exponent!(N31 = -31, succ N30, pred N32, neg P31, add <N30 as Exponent>::Add<R::Pred>, times <<N30 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N30 = -30, succ N29, pred N31, neg P30, add <N29 as Exponent>::Add<R::Pred>, times <<N29 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N15, pick Else, zero False);
exponent!(N29 = -29, succ N28, pred N30, neg P29, add <N28 as Exponent>::Add<R::Pred>, times <<N28 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N28 = -28, succ N27, pred N29, neg P28, add <N27 as Exponent>::Add<R::Pred>, times <<N27 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N14, pick Else, zero False);
exponent!(N27 = -27, succ N26, pred N28, neg P27, add <N26 as Exponent>::Add<R::Pred>, times <<N26 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N26 = -26, succ N25, pred N27, neg P26, add <N25 as Exponent>::Add<R::Pred>, times <<N25 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N13, pick Else, zero False);
exponent!(N25 = -25, succ N24, pred N26, neg P25, add <N24 as Exponent>::Add<R::Pred>, times <<N24 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N24 = -24, succ N23, pred N25, neg P24, add <N23 as Exponent>::Add<R::Pred>, times <<N23 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N12, pick Else, zero False);
exponent!(N23 = -23, succ N22, pred N24, neg P23, add <N22 as Exponent>::Add<R::Pred>, times <<N22 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N22 = -22, succ N21, pred N23, neg P22, add <N21 as Exponent>::Add<R::Pred>, times <<N21 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N11, pick Else, zero False);
exponent!(N21 = -21, succ N20, pred N22, neg P21, add <N20 as Exponent>::Add<R::Pred>, times <<N20 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N20 = -20, succ N19, pred N21, neg P20, add <N19 as Exponent>::Add<R::Pred>, times <<N19 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N10, pick Else, zero False);
exponent!(N19 = -19, succ N18, pred N20, neg P19, add <N18 as Exponent>::Add<R::Pred>, times <<N18 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N18 = -18, succ N17, pred N19, neg P18, add <N17 as Exponent>::Add<R::Pred>, times <<N17 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N9, pick Else, zero False);
exponent!(N17 = -17, succ N16, pred N18, neg P17, add <N16 as Exponent>::Add<R::Pred>, times <<N16 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N16 = -16, succ N15, pred N17, neg P16, add <N15 as Exponent>::Add<R::Pred>, times <<N15 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N8, pick Else, zero False);
exponent!(N15 = -15, succ N14, pred N16, neg P15, add <N14 as Exponent>::Add<R::Pred>, times <<N14 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N14 = -14, succ N13, pred N15, neg P14, add <N13 as Exponent>::Add<R::Pred>, times <<N13 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N7, pick Else, zero False);
exponent!(N13 = -13, succ N12, pred N14, neg P13, add <N12 as Exponent>::Add<R::Pred>, times <<N12 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N12 = -12, succ N11, pred N13, neg P12, add <N11 as Exponent>::Add<R::Pred>, times <<N11 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N6, pick Else, zero False);
exponent!(N11 = -11, succ N10, pred N12, neg P11, add <N10 as Exponent>::Add<R::Pred>, times <<N10 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N10 = -10, succ N9, pred N11, neg P10, add <N9 as Exponent>::Add<R::Pred>, times <<N9 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N5, pick Else, zero False);
exponent!(N9 = -9, succ N8, pred N10, neg P9, add <N8 as Exponent>::Add<R::Pred>, times <<N8 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N8 = -8, succ N7, pred N9, neg P8, add <N7 as Exponent>::Add<R::Pred>, times <<N7 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N4, pick Else, zero False);
exponent!(N7 = -7, succ N6, pred N8, neg P7, add <N6 as Exponent>::Add<R::Pred>, times <<N6 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N6 = -6, succ N5, pred N7, neg P6, add <N5 as Exponent>::Add<R::Pred>, times <<N5 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N3, pick Else, zero False);
exponent!(N5 = -5, succ N4, pred N6, neg P5, add <N4 as Exponent>::Add<R::Pred>, times <<N4 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick Else, zero False);
exponent!(N4 = -4, succ N3, pred N5, neg P4, add <N3 as Exponent>::Add<R::Pred>, times <<N3 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N2, pick Else, zero False);
exponent!(N3 = -3, succ N2, pred N4, neg P3, add <N2 as Exponent>::Add<R::Pred>, times <<N2 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick AtN3, zero False);
exponent!(N2 = -2, succ N1, pred N3, neg P2, add <N1 as Exponent>::Add<R::Pred>, times <<N1 as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half N1, pick AtN2, zero False);
exponent!(N1 = -1, succ Z, pred N2, neg P1, add <Z as Exponent>::Add<R::Pred>, times <<Z as Exponent>::Times<R> as Exponent>::Add<R::Neg>, half Overflow, pick AtN1, zero False);
exponent!(Z = 0, succ P1, pred N1, neg Z, add R, times Z, half Z, pick AtZ, zero True);
exponent!(P1 = 1, succ P2, pred Z, neg N1, add <Z as Exponent>::Add<R::Succ>, times <<Z as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick AtP1, zero False);
exponent!(P2 = 2, succ P3, pred P1, neg N2, add <P1 as Exponent>::Add<R::Succ>, times <<P1 as Exponent>::Times<R> as Exponent>::Add<R>, half P1, pick AtP2, zero False);
exponent!(P3 = 3, succ P4, pred P2, neg N3, add <P2 as Exponent>::Add<R::Succ>, times <<P2 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick AtP3, zero False);
exponent!(P4 = 4, succ P5, pred P3, neg N4, add <P3 as Exponent>::Add<R::Succ>, times <<P3 as Exponent>::Times<R> as Exponent>::Add<R>, half P2, pick Else, zero False);
exponent!(P5 = 5, succ P6, pred P4, neg N5, add <P4 as Exponent>::Add<R::Succ>, times <<P4 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P6 = 6, succ P7, pred P5, neg N6, add <P5 as Exponent>::Add<R::Succ>, times <<P5 as Exponent>::Times<R> as Exponent>::Add<R>, half P3, pick Else, zero False);
exponent!(P7 = 7, succ P8, pred P6, neg N7, add <P6 as Exponent>::Add<R::Succ>, times <<P6 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P8 = 8, succ P9, pred P7, neg N8, add <P7 as Exponent>::Add<R::Succ>, times <<P7 as Exponent>::Times<R> as Exponent>::Add<R>, half P4, pick Else, zero False);
exponent!(P9 = 9, succ P10, pred P8, neg N9, add <P8 as Exponent>::Add<R::Succ>, times <<P8 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P10 = 10, succ P11, pred P9, neg N10, add <P9 as Exponent>::Add<R::Succ>, times <<P9 as Exponent>::Times<R> as Exponent>::Add<R>, half P5, pick Else, zero False);
exponent!(P11 = 11, succ P12, pred P10, neg N11, add <P10 as Exponent>::Add<R::Succ>, times <<P10 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P12 = 12, succ P13, pred P11, neg N12, add <P11 as Exponent>::Add<R::Succ>, times <<P11 as Exponent>::Times<R> as Exponent>::Add<R>, half P6, pick Else, zero False);
exponent!(P13 = 13, succ P14, pred P12, neg N13, add <P12 as Exponent>::Add<R::Succ>, times <<P12 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P14 = 14, succ P15, pred P13, neg N14, add <P13 as Exponent>::Add<R::Succ>, times <<P13 as Exponent>::Times<R> as Exponent>::Add<R>, half P7, pick Else, zero False);
exponent!(P15 = 15, succ P16, pred P14, neg N15, add <P14 as Exponent>::Add<R::Succ>, times <<P14 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P16 = 16, succ P17, pred P15, neg N16, add <P15 as Exponent>::Add<R::Succ>, times <<P15 as Exponent>::Times<R> as Exponent>::Add<R>, half P8, pick Else, zero False);
exponent!(P17 = 17, succ P18, pred P16, neg N17, add <P16 as Exponent>::Add<R::Succ>, times <<P16 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P18 = 18, succ P19, pred P17, neg N18, add <P17 as Exponent>::Add<R::Succ>, times <<P17 as Exponent>::Times<R> as Exponent>::Add<R>, half P9, pick Else, zero False);
exponent!(P19 = 19, succ P20, pred P18, neg N19, add <P18 as Exponent>::Add<R::Succ>, times <<P18 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P20 = 20, succ P21, pred P19, neg N20, add <P19 as Exponent>::Add<R::Succ>, times <<P19 as Exponent>::Times<R> as Exponent>::Add<R>, half P10, pick Else, zero False);
exponent!(P21 = 21, succ P22, pred P20, neg N21, add <P20 as Exponent>::Add<R::Succ>, times <<P20 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P22 = 22, succ P23, pred P21, neg N22, add <P21 as Exponent>::Add<R::Succ>, times <<P21 as Exponent>::Times<R> as Exponent>::Add<R>, half P11, pick Else, zero False);
exponent!(P23 = 23, succ P24, pred P22, neg N23, add <P22 as Exponent>::Add<R::Succ>, times <<P22 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P24 = 24, succ P25, pred P23, neg N24, add <P23 as Exponent>::Add<R::Succ>, times <<P23 as Exponent>::Times<R> as Exponent>::Add<R>, half P12, pick Else, zero False);
exponent!(P25 = 25, succ P26, pred P24, neg N25, add <P24 as Exponent>::Add<R::Succ>, times <<P24 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P26 = 26, succ P27, pred P25, neg N26, add <P25 as Exponent>::Add<R::Succ>, times <<P25 as Exponent>::Times<R> as Exponent>::Add<R>, half P13, pick Else, zero False);
exponent!(P27 = 27, succ P28, pred P26, neg N27, add <P26 as Exponent>::Add<R::Succ>, times <<P26 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P28 = 28, succ P29, pred P27, neg N28, add <P27 as Exponent>::Add<R::Succ>, times <<P27 as Exponent>::Times<R> as Exponent>::Add<R>, half P14, pick Else, zero False);
exponent!(P29 = 29, succ P30, pred P28, neg N29, add <P28 as Exponent>::Add<R::Succ>, times <<P28 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P30 = 30, succ P31, pred P29, neg N30, add <P29 as Exponent>::Add<R::Succ>, times <<P29 as Exponent>::Times<R> as Exponent>::Add<R>, half P15, pick Else, zero False);
exponent!(P31 = 31, succ P32, pred P30, neg N31, add <P30 as Exponent>::Add<R::Succ>, times <<P30 as Exponent>::Times<R> as Exponent>::Add<R>, half Overflow, pick Else, zero False);
exponent!(P32 = 32, succ Overflow, pred P31, neg N32, add <P31 as Exponent>::Add<R::Succ>, times <<P31 as Exponent>::Times<R> as Exponent>::Add<R>, half P16, pick Else, zero False);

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
even!(Z);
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
