//! The rigid-linkage suspensions of a vehicle file, for the kinematics crate: the one place
//! where the file's hardpoint tables become `kandc_kinematics` suspensions, so that the CLI
//! and the figures read them through the validated vehicle, never from raw tables.

use kandc_kinematics::hardpoints::MemberMount;
use kandc_kinematics::{DoubleWishbone, KinematicsError, MultiLink, Suspension};

use crate::schema::Vehicle;

impl Vehicle {
    /// The front double wishbone as a rigid linkage (`[front.hardpoints]`).
    pub fn front_kinematics(&self) -> Result<Suspension, KinematicsError> {
        Suspension::double_wishbone(DoubleWishbone::new(&self.front.hardpoints)?)
    }

    /// The rear multi-link as a rigid linkage (`[rear.hardpoints]`, `[rear.members]`), with
    /// the spring and damper mounts so that their lengths are reported too.
    pub fn rear_kinematics(&self) -> Result<Suspension, KinematicsError> {
        let rear = &self.rear;
        let spring = MemberMount {
            member: rear.spring.member.clone(),
            chassis: rear.spring.chassis,
            member_point: rear.spring.member_point,
        };
        let damper = MemberMount {
            member: rear.damper.member.clone(),
            chassis: rear.damper.chassis,
            member_point: rear.damper.member_point,
        };
        Ok(Suspension::multi_link(MultiLink::new(
            &rear.hardpoints,
            &rear.members,
            Some(&spring),
            Some(&damper),
        )?))
    }
}
