MODULE Rob
    PROC rob_power_on()
        TPWrite "rob: POWER_ON event routine, EVENT_POWERON " \Bool:=EventType() = EVENT_POWERON;
    ENDPROC

    PROC rob_main()
        VAR num no;
        TPWrite "rob: EventType in main is EVENT_NONE " \Bool:=EventType() = EVENT_NONE;
        TPWrite "rob: " + GetTaskName(\TaskNo:=no) + " number " \Num:=no;
        TPWrite "rob: TaskRunRob " \Bool:=TaskRunRob();
        TPWrite "rob: T_PLC executing " \Bool:=TaskIsExecuting("T_PLC");
        ! T_PLC ends meanwhile.
        WaitTime 1;
        TPWrite "rob: T_PLC executing after 1 s " \Bool:=TaskIsExecuting("T_PLC");
        TPWrite "rob: T_PLC active " \Bool:=TaskIsActive("T_PLC");
    ENDPROC
ENDMODULE
