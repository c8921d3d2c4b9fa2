<!-- bounder's description on the parameter server (robot_description) and its link frames on
     /tf from /joint_states (robot_state_publisher), as a robot's bringup does. treward's nodes
     read the URDF from robot_description when the task file says model: param:/robot_description. -->
<launch>
  <arg name="publish_frames" default="true" doc="run robot_state_publisher (tf of every link from /joint_states)"/>
  <param name="robot_description" textfile="$(find bounder_description)/urdf/bounder.urdf"/>
  <node if="$(arg publish_frames)" pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
