// The seal of `Joint` cannot be implemented by hand either: its method takes a type that no
// code outside kinestat can name, so a joint of one's own neither omits it nor writes it.
use kinestat::joint::sealed::JointSeal;

enum WithoutTheSeal {}
impl JointSeal for WithoutTheSeal {}

enum WithATokenOfItsOwn {}
impl JointSeal for WithATokenOfItsOwn {
    fn seal(_: kinestat::joint::token::Token) {}
}

fn main() {}
