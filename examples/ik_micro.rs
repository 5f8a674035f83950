use kinestat::catalogue;
fn main() {
    let panda = catalogue::panda();
    for q in [panda.limits().middle()] {
        let j = panda.jacobian_tool_aligned(&q).unwrap();
        let m = j.as_si();
        let (mut l, mut a) = (0.0, 0.0);
        for c in 0..7 {
            for r in 0..3 {
                l += m[(r, c)] * m[(r, c)];
                a += m[(r + 3, c)] * m[(r + 3, c)];
            }
        }
        println!("panda L at middle = {}", (l / a).sqrt());
    }
    let ur5 = catalogue::ur5();
    let j = ur5.jacobian_tool_aligned(&ur5.limits().middle()).unwrap();
    let m = j.as_si();
    let (mut l, mut a) = (0.0, 0.0);
    for c in 0..6 {
        for r in 0..3 {
            l += m[(r, c)] * m[(r, c)];
            a += m[(r + 3, c)] * m[(r + 3, c)];
        }
    }
    println!("ur5 L at middle = {}", (l / a).sqrt());
}
