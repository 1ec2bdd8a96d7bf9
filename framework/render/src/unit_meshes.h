#pragma once
// The two shapes every entity is drawn with, scaled per entity.
#include <osg/Geometry>

namespace ves::render {

osg::ref_ptr<osg::Geometry> makeUnitBox();       // a unit cube centred on the origin, with face coordinates
osg::ref_ptr<osg::Geometry> makeUnitCylinder();  // unit diameter and height, about z

}  // namespace ves::render
