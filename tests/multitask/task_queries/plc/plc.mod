MODULE Plc
    PROC plc_start()
        TPWrite "plc: START event routine, EVENT_START " \Bool:=EventType() = EVENT_START;
    ENDPROC

    PROC plc_main()
        VAR num no;
        VAR num mec;
        TPWrite "plc: " + GetTaskName(\TaskNo:=no) + " number " \Num:=no;
        TPWrite "plc: its motion task " + GetTaskName(\MecTaskNo:=mec) + " number " \Num:=mec;
        TPWrite "plc: TaskRunMec " \Bool:=TaskRunMec();
        TPWrite "plc: T_ROB1 executing " \Bool:=TaskIsExecuting("T_ROB1");
        WaitTime 0.5;
    ENDPROC
ENDMODULE
