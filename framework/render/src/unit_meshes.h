#pragma once
// The two shapes every entity is drawn with, scaled per entity.
#include <osg/Geometry>

namespace ves::render {

osg::ref_ptr<osg::Geometry> makeUnitBox();       // a unit cube centred on the origin
osg::ref_ptr<osg::Geometry> makeUnitCylinder();  // unit diameter and height, about z
osg::ref_ptr<osg::Geometry> makeUnitBoxEdges();  // its twelve edges as dark lines

}  // namespace ves::render
