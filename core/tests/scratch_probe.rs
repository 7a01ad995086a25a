use foaic::*;
#[test]
fn probe() {
    let c = FopidConfig {
        kp: 0.05,
        ki: 1.0,
        kd: 0.0,
        output_limits: (-10.0, 10.0),
        ..FopidConfig::paper(0.0, 0.0, 0.0, 0.5, 0.8, 1e-3)
    };
    let f = Fopid::<5>::new(&c).unwrap();
    let mut st = FopidState::default();
    for n in 0..20_000 {
        let o = f.step(&mut st, 100.0);
        if n < 5 || n % 2000 == 0 {
            println!("{n} {o:?}");
        }
    }
}
