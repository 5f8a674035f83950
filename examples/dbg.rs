use kinestat::dimension::*;
use kinestat::{shape, Matrix, Metric};
use nalgebra::SMatrix;
type Rows = shape![Dimensionless, InverseLength, InverseLength];
type Joints = shape![Dimensionless, Length, Dimensionless, Length];
fn main() {
    let f = SMatrix::<f64,3,2>::from_column_slice(&[-0.4132908697513007,0.4361738499297097,-1.4815311556507882,-0.8331030565234047,-0.7714998563086768,-0.8767372448456547]);
    let c = SMatrix::<f64,2,4>::from_column_slice(&[1.4768883508339348,-0.5291655803915131,-1.8505174005855587,0.1341399000722157,-0.9782529681902246,0.0,-1.1381145203157483,0.20343638132991365]);
    let mu = SMatrix::<f64,3,3>::from_column_slice(&[4.290746425426793,2.0373504899842683,-0.7373142752980846,2.0373504899842683,6.275852249424028,3.702059594195898,-0.7373142752980846,3.702059594195898,3.7554094656996226]);
    let mx = SMatrix::<f64,4,4>::from_column_slice(&[6.251898610373676,-4.358938666118132,6.817270664512502,3.1406922255123715,-4.358938666118132,5.277391700007659,-2.6017494871887425,-2.4963146469372886,6.817270664512502,-2.6017494871887425,12.35763639423838,5.853711238036406,3.1406922255123715,-2.4963146469372886,5.853711238036406,5.800868441091187]);
    let a = Matrix::<Length, Rows, Joints>::from_si(f * c);
    let mu = Metric::<Mass, Rows>::from_si(mu).unwrap();
    let mx = Metric::<MomentOfInertia, Joints>::from_si(mx).unwrap();
    println!("{:?}", a.weighted_svd(&mu, &mx).unwrap());
    let x = a.weighted_inverse(&mu, &mx).unwrap();
    println!("{:e}", ((a * x * a).as_si() - a.as_si()).norm());
    let lu = mu.cholesky_si(); let lx = mx.cholesky_si();
    let b = lu.transpose() * a.as_si() * lx.transpose().try_inverse().unwrap();
    let bd = nalgebra::DMatrix::from_column_slice(3,4,b.as_slice());
    for e in [1.0, 5.0, 10.0] {
        let svd = nalgebra::SVD::try_new_unordered(bd.clone(), true, true, e*f64::EPSILON, 0).unwrap();
        println!("{e} {:e} {}", (svd.clone().recompose().unwrap() - &bd).norm(), svd.singular_values.transpose());
        let svd = nalgebra::SVD::try_new_unordered(bd.transpose(), true, true, e*f64::EPSILON, 0).unwrap();
        println!("T {e} {:e}", (svd.recompose().unwrap() - &bd.transpose()).norm());
    }
}
